<?xml version="1.0"?>
<!-- Test arm of the robot model tests. Joint origins are round numbers so that forward
     kinematics can be checked by hand; at q = 0 the flange sits at (0.9, 0, 1.3) with +z along +x.
     Meshes are found in every way a public robot package refers to them. -->
<robot name="six_axis">
  <material name="blue"><color rgba="0.1 0.2 0.8 1"/></material>
  <link name="base_link">
    <visual><geometry><mesh filename="package://test_robot/meshes/base.stl"/></geometry>
      <material name="blue"/></visual>
    <collision><geometry><mesh filename="package://test_robot/meshes/base.stl"/></geometry></collision>
  </link>
  <link name="link_1">
    <collision><origin xyz="0 0 0.01" rpy="0 0 0"/>
      <geometry><mesh filename="package://test_robot/meshes/link_1.stl" scale="1 1 1"/></geometry></collision>
  </link>
  <link name="link_2">
    <visual><geometry><mesh filename="package://test_robot/meshes/link_2.dae"/></geometry></visual>
    <collision><geometry><mesh filename="../meshes/link_2.stl"/></geometry></collision>
  </link>
  <link name="link_3">
    <collision><geometry><mesh filename="package://test_robot/meshes/link_3.stl" scale="1 2 2"/></geometry></collision>
  </link>
  <link name="link_4">
    <collision><origin xyz="0.1 0 0" rpy="0 0 0"/><geometry><box size="0.2 0.1 0.1"/></geometry></collision>
  </link>
  <link name="link_5">
    <collision><origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.05" length="0.1"/></geometry></collision>
  </link>
  <link name="link_6">
    <collision><geometry><sphere radius="0.04"/></geometry></collision>
  </link>
  <link name="flange"/>
  <link name="tool0"/>
  <joint name="joint_1" type="revolute">
    <parent link="base_link"/><child link="link_1"/>
    <origin xyz="0 0 0.4" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.967" upper="2.967" velocity="2.0" effort="500"/>
  </joint>
  <joint name="joint_2" type="revolute">
    <parent link="link_1"/><child link="link_2"/>
    <origin xyz="0.1 0 0.2" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-1.92" upper="1.92" velocity="2.0" effort="500"/>
  </joint>
  <joint name="joint_3" type="revolute">
    <parent link="link_2"/><child link="link_3"/>
    <origin xyz="0 0 0.6" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="1.4" velocity="2.0" effort="300"/>
  </joint>
  <joint name="joint_4" type="revolute">
    <parent link="link_3"/><child link="link_4"/>
    <origin xyz="0.5 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/>
    <limit lower="-3.14" upper="3.14" velocity="4.0" effort="100"/>
  </joint>
  <joint name="joint_5" type="revolute">
    <parent link="link_4"/><child link="link_5"/>
    <origin xyz="0.2 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2.09" upper="2.09" velocity="4.0" effort="100"/>
  </joint>
  <joint name="joint_6" type="continuous">
    <parent link="link_5"/><child link="link_6"/>
    <origin xyz="0.1 0 0" rpy="0 0 0"/><axis xyz="1 0 0"/>
    <limit velocity="6.0" effort="50"/>
  </joint>
  <joint name="flange_joint" type="fixed">
    <parent link="link_6"/><child link="flange"/>
    <origin xyz="0 0 0" rpy="0 1.5707963267948966 0"/>
  </joint>
  <joint name="tool0_joint" type="fixed">
    <parent link="flange"/><child link="tool0"/>
    <origin xyz="0 0 0.05" rpy="0 0 0"/>
  </joint>
</robot>
