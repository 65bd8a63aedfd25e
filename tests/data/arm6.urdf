<?xml version="1.0"?>
<!--
  A small six-axis arm written for tests/test_servo.py (our own, not a vendor's): the size,
  masses and joint limits of a 5 kg-payload cobot (shoulder 0.267 m high, upper arm 0.29 m,
  forearm 0.3 m, a spherical wrist 0.13 m to the flange; link masses 2.7 (base), 2.2, 1.7,
  1.4, 1.1, 1.2, 0.11 kg; efforts 50 50 32 32 32 20 N m; 3.14 rad/s). Inertias are those of
  solid cylinders of the link masses (they satisfy the triangle inequality). As third-party
  URDFs do, it declares joint damping and friction (1 N m s/rad, 1 N m), no motor
  armature, and collision geometry of the base and the first link that overlap at every
  joint angle (they share joint1's axis), so that a replay which simulates the arm's
  contacts with itself drags joint 1 through them.
  No TCP: the scene gives robot.tcp on link "link6".
-->
<robot name="arm6_test">
  <link name="link_base">
    <inertial><origin xyz="0 0 0.09"/><mass value="2.7"/>
      <inertia ixx="0.01143" ixy="0" ixz="0" iyy="0.01143" iyz="0" izz="0.00486"/></inertial>
    <collision><origin xyz="0 0 0.1" rpy="0 0 0"/><geometry><cylinder radius="0.06" length="0.2"/></geometry></collision>
  </link>
  <link name="link1">
    <inertial><origin xyz="0 0 0.0"/><mass value="2.2"/>
      <inertia ixx="0.004015" ixy="0" ixz="0" iyy="0.004015" iyz="0" izz="0.00275"/></inertial>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><cylinder radius="0.05" length="0.12"/></geometry></collision>
  </link>
  <link name="link2">
    <inertial><origin xyz="0 0 0.145"/><mass value="1.7"/>
      <inertia ixx="0.012775" ixy="0" ixz="0" iyy="0.012775" iyz="0" izz="0.0017212"/></inertial>
    <collision><origin xyz="0 0 0.145" rpy="0 0 0"/><geometry><cylinder radius="0.045" length="0.25"/></geometry></collision>
  </link>
  <link name="link3">
    <inertial><origin xyz="0.15 0 0"/><mass value="1.4"/>
      <inertia ixx="0.00112" ixy="0" ixz="0" iyy="0.01106" iyz="0" izz="0.01106"/></inertial>
    <collision><origin xyz="0.15 0 0" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.04" length="0.22"/></geometry></collision>
  </link>
  <link name="link4">
    <inertial><origin xyz="0.02 0 0"/><mass value="1.1"/>
      <inertia ixx="0.00067375" ixy="0" ixz="0" iyy="0.00092354" iyz="0" izz="0.00092354"/></inertial>
  </link>
  <link name="link5">
    <inertial><origin xyz="0.04 0 0"/><mass value="1.2"/>
      <inertia ixx="0.000735" ixy="0" ixz="0" iyy="0.0010075" iyz="0" izz="0.0010075"/></inertial>
  </link>
  <link name="link6">
    <inertial><origin xyz="0.005 0 0"/><mass value="0.11"/>
      <inertia ixx="6.7375e-05" ixy="0" ixz="0" iyy="3.4604e-05" iyz="0" izz="3.4604e-05"/></inertial>
  </link>
  <joint name="joint1" type="revolute">
    <parent link="link_base"/><child link="link1"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="50" velocity="3.14"/>
    <dynamics damping="1.0" friction="1.0"/>
  </joint>
  <joint name="joint2" type="revolute">
    <parent link="link1"/><child link="link2"/>
    <origin xyz="0 0 0.067" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2.0" upper="2.0" effort="50" velocity="3.14"/>
    <dynamics damping="1.0" friction="1.0"/>
  </joint>
  <joint name="joint3" type="revolute">
    <parent link="link2"/><child link="link3"/>
    <origin xyz="0 0 0.29" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="32" velocity="3.14"/>
    <dynamics damping="1.0" friction="1.0"/>
  </joint>
  <joint name="joint4" type="revolute">
    <parent link="link3"/><child link="link4"/>
    <origin xyz="0.3 0 0" rpy="0 0 0"/><axis xyz="1 0 0"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="32" velocity="3.14"/>
    <dynamics damping="1.0" friction="1.0"/>
  </joint>
  <joint name="joint5" type="revolute">
    <parent link="link4"/><child link="link5"/>
    <origin xyz="0.05 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2.0" upper="2.0" effort="32" velocity="3.14"/>
    <dynamics damping="1.0" friction="1.0"/>
  </joint>
  <joint name="joint6" type="revolute">
    <parent link="link5"/><child link="link6"/>
    <origin xyz="0.08 0 0" rpy="0 0 0"/><axis xyz="1 0 0"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="20" velocity="3.14"/>
    <dynamics damping="1.0" friction="1.0"/>
  </joint>
</robot>
