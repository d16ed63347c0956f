<?xml version="1.0"?>
<!-- Three-finger test hand with 11 joints and no mimic tags (graspsim tests/data/robots, written by tools/robotgen/wild_robots.py): F1, F2 side by side with a scissor spread of +-0.2 rad, the thumb T opposite; positive flexion (about local +y) closes; effort 100 N m on every joint. -->
<robot name="wild_hand">
  <link name="wh_palm">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.6"/>
      <inertia ixx="0.00058" ixy="0" ixz="0" iyy="0.0008" iyz="0" izz="0.00122"/></inertial>
    <visual><origin xyz="0 0 0"/><geometry><box size="0.12 0.1 0.04"/></geometry><material name="c"><color rgba="0.2 0.2 0.2 1"/></material></visual>
    <collision><origin xyz="0 0 0"/><geometry><box size="0.12 0.1 0.04"/></geometry></collision>
  </link>
  <link name="t_base">
    <inertial><origin xyz="0 0 0.01" rpy="0 0 0"/><mass value="0.05"/>
      <inertia ixx="3.016666667e-06" ixy="0" ixz="0" iyy="3.016666667e-06" iyz="0" izz="2.7e-06"/></inertial>
    <visual><origin xyz="0 0 0.01"/><geometry><box size="0.018 0.018 0.02"/></geometry><material name="c"><color rgba="0.4 0.4 0.4 1"/></material></visual>
    <collision><origin xyz="0 0 0.01"/><geometry><box size="0.018 0.018 0.02"/></geometry></collision>
  </link>
  <link name="t_proximal_link">
    <inertial><origin xyz="0 0 0.0275" rpy="0 0 0"/><mass value="0.08"/>
      <inertia ixx="2.232666667e-05" ixy="0" ixz="0" iyy="2.232666667e-05" iyz="0" izz="4.32e-06"/></inertial>
    <visual><origin xyz="0 0 0.0275"/><geometry><box size="0.018 0.018 0.055"/></geometry><material name="c"><color rgba="0.55 0.55 0.6 1"/></material></visual>
    <collision><origin xyz="0 0 0.0275"/><geometry><box size="0.018 0.018 0.055"/></geometry></collision>
  </link>
  <link name="t_middle_link">
    <inertial><origin xyz="0 0 0.019" rpy="0 0 0"/><mass value="0.05"/>
      <inertia ixx="7.366666667e-06" ixy="0" ixz="0" iyy="7.366666667e-06" iyz="0" izz="2.7e-06"/></inertial>
    <visual><origin xyz="0 0 0.019"/><geometry><box size="0.018 0.018 0.038"/></geometry><material name="c"><color rgba="0.55 0.55 0.6 1"/></material></visual>
    <collision><origin xyz="0 0 0.019"/><geometry><box size="0.018 0.018 0.038"/></geometry></collision>
  </link>
  <link name="t_distal_link">
    <inertial><origin xyz="0 0 0.015" rpy="0 0 0"/><mass value="0.03"/>
      <inertia ixx="3.06e-06" ixy="0" ixz="0" iyy="3.94e-06" iyz="0" izz="2.5e-06"/></inertial>
    <visual><origin xyz="0 0 0.015"/><geometry><box size="0.026 0.018 0.03"/></geometry><material name="c"><color rgba="0.55 0.55 0.6 1"/></material></visual>
    <collision><origin xyz="0 0 0.015"/><geometry><box size="0.026 0.018 0.03"/></geometry></collision>
  </link>
  <link name="f1_mount">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.02"/>
      <inertia ixx="3.333333333e-07" ixy="0" ixz="0" iyy="3.333333333e-07" iyz="0" izz="3.333333333e-07"/></inertial>
  </link>
  <link name="f1_base">
    <inertial><origin xyz="0 0 0.01" rpy="0 0 0"/><mass value="0.05"/>
      <inertia ixx="3.016666667e-06" ixy="0" ixz="0" iyy="3.016666667e-06" iyz="0" izz="2.7e-06"/></inertial>
    <visual><origin xyz="0 0 0.01"/><geometry><box size="0.018 0.018 0.02"/></geometry><material name="c"><color rgba="0.4 0.4 0.4 1"/></material></visual>
    <collision><origin xyz="0 0 0.01"/><geometry><box size="0.018 0.018 0.02"/></geometry></collision>
  </link>
  <link name="f1_proximal_link">
    <inertial><origin xyz="0 0 0.0275" rpy="0 0 0"/><mass value="0.08"/>
      <inertia ixx="2.232666667e-05" ixy="0" ixz="0" iyy="2.232666667e-05" iyz="0" izz="4.32e-06"/></inertial>
    <visual><origin xyz="0 0 0.0275"/><geometry><box size="0.018 0.018 0.055"/></geometry><material name="c"><color rgba="0.55 0.55 0.6 1"/></material></visual>
    <collision><origin xyz="0 0 0.0275"/><geometry><box size="0.018 0.018 0.055"/></geometry></collision>
  </link>
  <link name="f1_middle_link">
    <inertial><origin xyz="0 0 0.019" rpy="0 0 0"/><mass value="0.05"/>
      <inertia ixx="7.366666667e-06" ixy="0" ixz="0" iyy="7.366666667e-06" iyz="0" izz="2.7e-06"/></inertial>
    <visual><origin xyz="0 0 0.019"/><geometry><box size="0.018 0.018 0.038"/></geometry><material name="c"><color rgba="0.55 0.55 0.6 1"/></material></visual>
    <collision><origin xyz="0 0 0.019"/><geometry><box size="0.018 0.018 0.038"/></geometry></collision>
  </link>
  <link name="f1_distal_link">
    <inertial><origin xyz="0 0 0.015" rpy="0 0 0"/><mass value="0.03"/>
      <inertia ixx="3.06e-06" ixy="0" ixz="0" iyy="3.94e-06" iyz="0" izz="2.5e-06"/></inertial>
    <visual><origin xyz="0 0 0.015"/><geometry><box size="0.026 0.018 0.03"/></geometry><material name="c"><color rgba="0.55 0.55 0.6 1"/></material></visual>
    <collision><origin xyz="0 0 0.015"/><geometry><box size="0.026 0.018 0.03"/></geometry></collision>
  </link>
  <link name="f2_mount">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.02"/>
      <inertia ixx="3.333333333e-07" ixy="0" ixz="0" iyy="3.333333333e-07" iyz="0" izz="3.333333333e-07"/></inertial>
  </link>
  <link name="f2_base">
    <inertial><origin xyz="0 0 0.01" rpy="0 0 0"/><mass value="0.05"/>
      <inertia ixx="3.016666667e-06" ixy="0" ixz="0" iyy="3.016666667e-06" iyz="0" izz="2.7e-06"/></inertial>
    <visual><origin xyz="0 0 0.01"/><geometry><box size="0.018 0.018 0.02"/></geometry><material name="c"><color rgba="0.4 0.4 0.4 1"/></material></visual>
    <collision><origin xyz="0 0 0.01"/><geometry><box size="0.018 0.018 0.02"/></geometry></collision>
  </link>
  <link name="f2_proximal_link">
    <inertial><origin xyz="0 0 0.0275" rpy="0 0 0"/><mass value="0.08"/>
      <inertia ixx="2.232666667e-05" ixy="0" ixz="0" iyy="2.232666667e-05" iyz="0" izz="4.32e-06"/></inertial>
    <visual><origin xyz="0 0 0.0275"/><geometry><box size="0.018 0.018 0.055"/></geometry><material name="c"><color rgba="0.55 0.55 0.6 1"/></material></visual>
    <collision><origin xyz="0 0 0.0275"/><geometry><box size="0.018 0.018 0.055"/></geometry></collision>
  </link>
  <link name="f2_middle_link">
    <inertial><origin xyz="0 0 0.019" rpy="0 0 0"/><mass value="0.05"/>
      <inertia ixx="7.366666667e-06" ixy="0" ixz="0" iyy="7.366666667e-06" iyz="0" izz="2.7e-06"/></inertial>
    <visual><origin xyz="0 0 0.019"/><geometry><box size="0.018 0.018 0.038"/></geometry><material name="c"><color rgba="0.55 0.55 0.6 1"/></material></visual>
    <collision><origin xyz="0 0 0.019"/><geometry><box size="0.018 0.018 0.038"/></geometry></collision>
  </link>
  <link name="f2_distal_link">
    <inertial><origin xyz="0 0 0.015" rpy="0 0 0"/><mass value="0.03"/>
      <inertia ixx="3.06e-06" ixy="0" ixz="0" iyy="3.94e-06" iyz="0" izz="2.5e-06"/></inertial>
    <visual><origin xyz="0 0 0.015"/><geometry><box size="0.026 0.018 0.03"/></geometry><material name="c"><color rgba="0.55 0.55 0.6 1"/></material></visual>
    <collision><origin xyz="0 0 0.015"/><geometry><box size="0.026 0.018 0.03"/></geometry></collision>
  </link>
  <joint name="t_mount_joint" type="fixed">
    <parent link="wh_palm"/><child link="t_base"/>
    <origin xyz="-0.045 0 0.02" rpy="0 0 0"/>
  </joint>
  <joint name="t_proximal" type="revolute">
    <parent link="t_base"/><child link="t_proximal_link"/>
    <origin xyz="0 0 0.02" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.6" upper="1.6" effort="100" velocity="1"/>
    <dynamics damping="0.05" friction="0.0"/>
  </joint>
  <joint name="t_middle" type="revolute">
    <parent link="t_proximal_link"/><child link="t_middle_link"/>
    <origin xyz="0 0 0.055" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.6" upper="1.6" effort="100" velocity="1"/>
    <dynamics damping="0.05" friction="0.0"/>
  </joint>
  <joint name="t_distal" type="revolute">
    <parent link="t_middle_link"/><child link="t_distal_link"/>
    <origin xyz="0 0 0.038" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.2" upper="1.2" effort="100" velocity="1"/>
    <dynamics damping="0.05" friction="0.0"/>
  </joint>
  <joint name="f1_mount_joint" type="fixed">
    <parent link="wh_palm"/><child link="f1_mount"/>
    <origin xyz="0.045 0.03 0.02" rpy="0 0 3.141592654"/>
  </joint>
  <joint name="f1_spread" type="revolute">
    <parent link="f1_mount"/><child link="f1_base"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.2" upper="0.2" effort="100" velocity="1"/>
    <dynamics damping="0.05" friction="0.0"/>
  </joint>
  <joint name="f1_proximal" type="revolute">
    <parent link="f1_base"/><child link="f1_proximal_link"/>
    <origin xyz="0 0 0.02" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.6" upper="1.6" effort="100" velocity="1"/>
    <dynamics damping="0.05" friction="0.0"/>
  </joint>
  <joint name="f1_middle" type="revolute">
    <parent link="f1_proximal_link"/><child link="f1_middle_link"/>
    <origin xyz="0 0 0.055" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.6" upper="1.6" effort="100" velocity="1"/>
    <dynamics damping="0.05" friction="0.0"/>
  </joint>
  <joint name="f1_distal" type="revolute">
    <parent link="f1_middle_link"/><child link="f1_distal_link"/>
    <origin xyz="0 0 0.038" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.2" upper="1.2" effort="100" velocity="1"/>
    <dynamics damping="0.05" friction="0.0"/>
  </joint>
  <joint name="f2_mount_joint" type="fixed">
    <parent link="wh_palm"/><child link="f2_mount"/>
    <origin xyz="0.045 -0.03 0.02" rpy="0 0 3.141592654"/>
  </joint>
  <joint name="f2_spread" type="revolute">
    <parent link="f2_mount"/><child link="f2_base"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.2" upper="0.2" effort="100" velocity="1"/>
    <dynamics damping="0.05" friction="0.0"/>
  </joint>
  <joint name="f2_proximal" type="revolute">
    <parent link="f2_base"/><child link="f2_proximal_link"/>
    <origin xyz="0 0 0.02" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.6" upper="1.6" effort="100" velocity="1"/>
    <dynamics damping="0.05" friction="0.0"/>
  </joint>
  <joint name="f2_middle" type="revolute">
    <parent link="f2_proximal_link"/><child link="f2_middle_link"/>
    <origin xyz="0 0 0.055" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.6" upper="1.6" effort="100" velocity="1"/>
    <dynamics damping="0.05" friction="0.0"/>
  </joint>
  <joint name="f2_distal" type="revolute">
    <parent link="f2_middle_link"/><child link="f2_distal_link"/>
    <origin xyz="0 0 0.038" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.2" upper="1.2" effort="100" velocity="1"/>
    <dynamics damping="0.05" friction="0.0"/>
  </joint>
</robot>
