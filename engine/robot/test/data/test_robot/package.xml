<?xml version="1.0"?>
<package format="3">
  <name>test_robot</name>
  <version>0.1.0</version>
  <description>Test robot description of PickingDK's robot model tests.</description>
  <maintainer email="dev@pickingdk.invalid">PickingDK</maintainer>
  <license>Apache-2.0</license>
  <buildtool_depend>ament_cmake</buildtool_depend>
  <export><build_type>ament_cmake</build_type></export>
</package>
