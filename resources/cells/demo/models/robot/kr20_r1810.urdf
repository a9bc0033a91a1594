<?xml version="1.0"?>
<!-- Demo robot of PickingDK: a 6-axis arm of the 20 kg / 1.81 m reach class, modelled on the
     published dimensions of the KUKA KR 20 R1810-2 (A2 520 mm above the floor, A1-A2 offset
     160 mm, upper arm 780 mm, forearm offset 150 mm, A3 to wrist 860 mm, wrist to flange 153 mm)
     and its datasheet axis ranges and speeds. Not a KUKA product model: the meshes are simple
     solids written by scripts/make_demo_robot_meshes.py.
     Frames follow REP-103 (x forward, z up); joint values follow the right-hand rule about each
     axis, not KUKA's controller signs. At all zeros the upper arm is vertical, the forearm
     horizontal and the flange (+z) points along +x: q2 = A2 + 90 deg, q3 = A3 - 90 deg. -->
<robot name="kr20_r1810">
  <material name="orange"><color rgba="1.0 0.42 0.0 1.0"/></material>
  <material name="dark_grey"><color rgba="0.25 0.25 0.27 1.0"/></material>
  <material name="steel"><color rgba="0.7 0.7 0.72 1.0"/></material>
  <link name="base_link">
    <visual><geometry><mesh filename="meshes/base_link.stl"/></geometry><material name="dark_grey"/></visual>
    <collision><geometry><mesh filename="meshes/base_link.stl"/></geometry></collision>
  </link>
  <link name="link_1">
    <visual><geometry><mesh filename="meshes/link_1.stl"/></geometry><material name="orange"/></visual>
    <collision><geometry><mesh filename="meshes/link_1.stl"/></geometry></collision>
  </link>
  <link name="link_2">
    <visual><geometry><mesh filename="meshes/link_2.stl"/></geometry><material name="orange"/></visual>
    <collision><geometry><mesh filename="meshes/link_2.stl"/></geometry></collision>
  </link>
  <link name="link_3">
    <visual><geometry><mesh filename="meshes/link_3.stl"/></geometry><material name="orange"/></visual>
    <collision><geometry><mesh filename="meshes/link_3.stl"/></geometry></collision>
  </link>
  <link name="link_4">
    <visual><geometry><mesh filename="meshes/link_4.stl"/></geometry><material name="orange"/></visual>
    <collision><geometry><mesh filename="meshes/link_4.stl"/></geometry></collision>
  </link>
  <link name="link_5">
    <visual><geometry><mesh filename="meshes/link_5.stl"/></geometry><material name="orange"/></visual>
    <collision><geometry><mesh filename="meshes/link_5.stl"/></geometry></collision>
  </link>
  <link name="link_6">
    <visual><geometry><mesh filename="meshes/link_6.stl"/></geometry><material name="steel"/></visual>
    <collision><geometry><mesh filename="meshes/link_6.stl"/></geometry></collision>
  </link>
  <link name="flange"/>
  <joint name="joint_1" type="revolute">
    <parent link="base_link"/><child link="link_1"/>
    <origin xyz="0 0 0.22" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.228859" upper="3.228859" velocity="3.490659" effort="1810"/>  <!-- -185 .. 185 deg, 200 deg/s -->
  </joint>
  <joint name="joint_2" type="revolute">
    <parent link="link_1"/><child link="link_2"/>
    <origin xyz="0.16 0 0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.658063" upper="2.705260" velocity="2.994985" effort="1569"/>  <!-- -95 .. 155 deg, 171.6 deg/s -->
  </joint>
  <joint name="joint_3" type="revolute">
    <parent link="link_2"/><child link="link_3"/>
    <origin xyz="0 0 0.78" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.979351" upper="1.483530" velocity="3.316126" effort="793"/>  <!-- -228 .. 85 deg, 190 deg/s -->
  </joint>
  <joint name="joint_4" type="revolute">
    <parent link="link_3"/><child link="link_4"/>
    <origin xyz="0.3 0 0.15" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-6.108652" upper="6.108652" velocity="7.504916" effort="249"/>  <!-- -350 .. 350 deg, 430 deg/s -->
  </joint>
  <joint name="joint_5" type="revolute">
    <parent link="link_4"/><child link="link_5"/>
    <origin xyz="0.56 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.268928" upper="2.268928" velocity="7.504916" effort="239"/>  <!-- -130 .. 130 deg, 430 deg/s -->
  </joint>
  <joint name="joint_6" type="revolute">
    <parent link="link_5"/><child link="link_6"/>
    <origin xyz="0.153 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-6.108652" upper="6.108652" velocity="10.995574" effort="105"/>  <!-- -350 .. 350 deg, 630 deg/s -->
  </joint>
  <joint name="flange_joint" type="fixed">
    <parent link="link_6"/><child link="flange"/>
    <origin xyz="0 0 0" rpy="0 1.5707963267948966 0"/>
  </joint>
</robot>
