<?xml version="1.0"?>
<!-- 6-DOF test arm (graspsim tests/data/robots, written by tools/robotgen/wild_robots.py): pedestal 0.80 m, shoulder 0.10 m, upper arm 0.40 m, forearm 0.35 m, wrist 0.06 m; the flange faces +z of arm6_flange. -->
<robot name="arm6">
  <link name="arm6_base">
    <inertial><origin xyz="0 0 0.4" rpy="0 0 0"/><mass value="20"/>
      <inertia ixx="1.133333333" ixy="0" ixz="0" iyy="1.133333333" iyz="0" izz="0.1333333333"/></inertial>
    <visual><origin xyz="0 0 0.4"/><geometry><box size="0.2 0.2 0.8"/></geometry><material name="c"><color rgba="0.3 0.3 0.35 1"/></material></visual>
    <collision><origin xyz="0 0 0.4"/><geometry><box size="0.2 0.2 0.8"/></geometry></collision>
  </link>
  <link name="arm6_shoulder">
    <inertial><origin xyz="0 0 0.05" rpy="0 0 0"/><mass value="3"/>
      <inertia ixx="0.0052" ixy="0" ixz="0" iyy="0.0052" iyz="0" izz="0.0054"/></inertial>
    <visual><origin xyz="0 0 0.05"/><geometry><cylinder radius="0.06" length="0.1"/></geometry><material name="c"><color rgba="0.85 0.55 0.2 1"/></material></visual>
    <collision><origin xyz="0 0 0.05"/><geometry><cylinder radius="0.06" length="0.1"/></geometry></collision>
  </link>
  <link name="arm6_upper_arm">
    <inertial><origin xyz="0 0 0.2" rpy="0 0 0"/><mass value="3"/>
      <inertia ixx="0.041875" ixy="0" ixz="0" iyy="0.041875" iyz="0" izz="0.00375"/></inertial>
    <visual><origin xyz="0 0 0.2"/><geometry><cylinder radius="0.05" length="0.4"/></geometry><material name="c"><color rgba="0.85 0.55 0.2 1"/></material></visual>
    <collision><origin xyz="0 0 0.2"/><geometry><cylinder radius="0.05" length="0.4"/></geometry></collision>
  </link>
  <link name="arm6_forearm">
    <inertial><origin xyz="0 0 0.175" rpy="0 0 0"/><mass value="2"/>
      <inertia ixx="0.02121666667" ixy="0" ixz="0" iyy="0.02121666667" iyz="0" izz="0.0016"/></inertial>
    <visual><origin xyz="0 0 0.175"/><geometry><cylinder radius="0.04" length="0.35"/></geometry><material name="c"><color rgba="0.85 0.55 0.2 1"/></material></visual>
    <collision><origin xyz="0 0 0.175"/><geometry><cylinder radius="0.04" length="0.35"/></geometry></collision>
  </link>
  <link name="arm6_wrist_base">
    <inertial><origin xyz="0 0 0.01" rpy="0 0 0"/><mass value="0.4"/>
      <inertia ixx="0.0001358333333" ixy="0" ixz="0" iyy="0.0001358333333" iyz="0" izz="0.000245"/></inertial>
    <visual><origin xyz="0 0 0.01"/><geometry><cylinder radius="0.035" length="0.02"/></geometry><material name="c"><color rgba="0.85 0.55 0.2 1"/></material></visual>
    <collision><origin xyz="0 0 0.01"/><geometry><cylinder radius="0.035" length="0.02"/></geometry></collision>
  </link>
  <link name="arm6_wrist">
    <inertial><origin xyz="0 0 0.03" rpy="0 0 0"/><mass value="0.4"/>
      <inertia ixx="0.0002425" ixy="0" ixz="0" iyy="0.0002425" iyz="0" izz="0.000245"/></inertial>
    <visual><origin xyz="0 0 0.03"/><geometry><cylinder radius="0.035" length="0.06"/></geometry><material name="c"><color rgba="0.85 0.55 0.2 1"/></material></visual>
    <collision><origin xyz="0 0 0.03"/><geometry><cylinder radius="0.035" length="0.06"/></geometry></collision>
  </link>
  <link name="arm6_flange">
    <inertial><origin xyz="0 0 0.0075" rpy="0 0 0"/><mass value="0.2"/>
      <inertia ixx="8.375e-05" ixy="0" ixz="0" iyy="8.375e-05" iyz="0" izz="0.00016"/></inertial>
    <visual><origin xyz="0 0 0.0075"/><geometry><cylinder radius="0.04" length="0.015"/></geometry><material name="c"><color rgba="0.85 0.55 0.2 1"/></material></visual>
    <collision><origin xyz="0 0 0.0075"/><geometry><cylinder radius="0.04" length="0.015"/></geometry></collision>
  </link>
  <joint name="arm6_shoulder_pan" type="revolute">
    <parent link="arm6_base"/><child link="arm6_shoulder"/>
    <origin xyz="0 0 0.8" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="150" velocity="2"/>
    <dynamics damping="0.05" friction="0.0"/>
  </joint>
  <joint name="arm6_shoulder_lift" type="revolute">
    <parent link="arm6_shoulder"/><child link="arm6_upper_arm"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.2" upper="2.2" effort="150" velocity="2"/>
    <dynamics damping="0.05" friction="0.0"/>
  </joint>
  <joint name="arm6_elbow" type="revolute">
    <parent link="arm6_upper_arm"/><child link="arm6_forearm"/>
    <origin xyz="0 0 0.4" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="2.6" effort="80" velocity="2"/>
    <dynamics damping="0.05" friction="0.0"/>
  </joint>
  <joint name="arm6_forearm_roll" type="revolute">
    <parent link="arm6_forearm"/><child link="arm6_wrist_base"/>
    <origin xyz="0 0 0.35" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="30" velocity="2"/>
    <dynamics damping="0.05" friction="0.0"/>
  </joint>
  <joint name="arm6_wrist_pitch" type="revolute">
    <parent link="arm6_wrist_base"/><child link="arm6_wrist"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="30" velocity="2"/>
    <dynamics damping="0.05" friction="0.0"/>
  </joint>
  <joint name="arm6_wrist_roll" type="revolute">
    <parent link="arm6_wrist"/><child link="arm6_flange"/>
    <origin xyz="0 0 0.06" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="20" velocity="2"/>
    <dynamics damping="0.05" friction="0.0"/>
  </joint>
</robot>
