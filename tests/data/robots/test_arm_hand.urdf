<?xml version="1.0"?>
<!-- Small 7-DOF arm with a three-finger hand, primitives only: a test robot for graspsim robots/ tests.
     Arm: shoulder yaw/pitch/roll at 0.3 m, upper arm 0.3 m, elbow, forearm 0.25 m, wrist roll/pitch/roll.
     Hand: palm 9 x 9 x 2 cm (surface at z = +0.01 of palm_link, normal +z); F1, F2 with spread + proximal
     + distal, thumb T with proximal + distal (distal mimics proximal x 0.5). At q = 0 fingers point along +z. -->
<robot name="test_arm_hand">
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.15" rpy="0 0 0"/>
      <mass value="5.0"/>
      <inertia ixx="0.05" ixy="0" ixz="0" iyy="0.05" iyz="0" izz="0.02"/>
    </inertial>
    <collision><origin xyz="0 0 0.15"/><geometry><box size="0.12 0.12 0.3"/></geometry></collision>
  </link>
  <link name="link1">
    <inertial>
      <origin xyz="0 0 0.01" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.0004333333333333333" ixy="0" ixz="0" iyy="0.0004333333333333333" iyz="0" izz="0.0008"/>
    </inertial>
    <collision><origin xyz="0 0 0.01" rpy="0 0 0"/><geometry><cylinder radius="0.04" length="0.02"/></geometry></collision>
    <visual><origin xyz="0 0 0.01" rpy="0 0 0"/><geometry><cylinder radius="0.04" length="0.02"/></geometry></visual>
  </link>
  <joint name="j1" type="revolute">
    <parent link="base_link"/><child link="link1"/>
    <origin xyz="0 0 0.3" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="50" velocity="2.0"/>
  </joint>
  <link name="link2">
    <inertial>
      <origin xyz="0 0 0.01" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.0004333333333333333" ixy="0" ixz="0" iyy="0.0004333333333333333" iyz="0" izz="0.0008"/>
    </inertial>
    <collision><origin xyz="0 0 0.01" rpy="0 0 0"/><geometry><cylinder radius="0.04" length="0.02"/></geometry></collision>
    <visual><origin xyz="0 0 0.01" rpy="0 0 0"/><geometry><cylinder radius="0.04" length="0.02"/></geometry></visual>
  </link>
  <joint name="j2" type="revolute">
    <parent link="link1"/><child link="link2"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.9" upper="1.9" effort="50" velocity="2.0"/>
  </joint>
  <link name="link3">
    <inertial>
      <origin xyz="0 0 0.15" rpy="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.015799999999999998" ixy="0" ixz="0" iyy="0.015799999999999998" iyz="0" izz="0.0016"/>
    </inertial>
    <collision><origin xyz="0 0 0.15" rpy="0 0 0"/><geometry><cylinder radius="0.04" length="0.3"/></geometry></collision>
    <visual><origin xyz="0 0 0.15" rpy="0 0 0"/><geometry><cylinder radius="0.04" length="0.3"/></geometry></visual>
  </link>
  <joint name="j3" type="revolute">
    <parent link="link2"/><child link="link3"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="50" velocity="2.0"/>
  </joint>
  <link name="link4">
    <inertial>
      <origin xyz="0 0 0.01" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.0004333333333333333" ixy="0" ixz="0" iyy="0.0004333333333333333" iyz="0" izz="0.0008"/>
    </inertial>
    <collision><origin xyz="0 0 0.01" rpy="0 0 0"/><geometry><cylinder radius="0.04" length="0.02"/></geometry></collision>
    <visual><origin xyz="0 0 0.01" rpy="0 0 0"/><geometry><cylinder radius="0.04" length="0.02"/></geometry></visual>
  </link>
  <joint name="j4" type="revolute">
    <parent link="link3"/><child link="link4"/>
    <origin xyz="0 0 0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.4" upper="2.4" effort="50" velocity="2.0"/>
  </joint>
  <link name="link5">
    <inertial>
      <origin xyz="0 0 0.125" rpy="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.011216666666666666" ixy="0" ixz="0" iyy="0.011216666666666666" iyz="0" izz="0.0016"/>
    </inertial>
    <collision><origin xyz="0 0 0.125" rpy="0 0 0"/><geometry><cylinder radius="0.04" length="0.25"/></geometry></collision>
    <visual><origin xyz="0 0 0.125" rpy="0 0 0"/><geometry><cylinder radius="0.04" length="0.25"/></geometry></visual>
  </link>
  <joint name="j5" type="revolute">
    <parent link="link4"/><child link="link5"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="10" velocity="2.0"/>
  </joint>
  <link name="link6">
    <inertial>
      <origin xyz="0 0 0.01" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.0004333333333333333" ixy="0" ixz="0" iyy="0.0004333333333333333" iyz="0" izz="0.0008"/>
    </inertial>
    <collision><origin xyz="0 0 0.01" rpy="0 0 0"/><geometry><cylinder radius="0.04" length="0.02"/></geometry></collision>
    <visual><origin xyz="0 0 0.01" rpy="0 0 0"/><geometry><cylinder radius="0.04" length="0.02"/></geometry></visual>
  </link>
  <joint name="j6" type="revolute">
    <parent link="link5"/><child link="link6"/>
    <origin xyz="0 0 0.25" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.9" upper="1.9" effort="10" velocity="2.0"/>
  </joint>
  <link name="link7">
    <inertial>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.0006083333333333333" ixy="0" ixz="0" iyy="0.0006083333333333333" iyz="0" izz="0.0008"/>
    </inertial>
    <collision><origin xyz="0 0 0.025" rpy="0 0 0"/><geometry><cylinder radius="0.04" length="0.05"/></geometry></collision>
    <visual><origin xyz="0 0 0.025" rpy="0 0 0"/><geometry><cylinder radius="0.04" length="0.05"/></geometry></visual>
  </link>
  <joint name="j7" type="revolute">
    <parent link="link6"/><child link="link7"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="10" velocity="2.0"/>
  </joint>
  <link name="palm_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.0004" ixy="0" ixz="0" iyy="0.0004" iyz="0" izz="0.0007"/>
    </inertial>
    <collision><geometry><box size="0.09 0.09 0.02"/></geometry></collision>
    <visual><geometry><mesh filename="package://test_robot_meshes/palm.obj" scale="0.09 0.09 0.02"/></geometry></visual>
  </link>
  <joint name="palm_mount" type="fixed">
    <parent link="link7"/><child link="palm_link"/>
    <origin xyz="0 0 0.06" rpy="0 0 0"/>
  </joint>
  <link name="f1_base">
    <inertial>
      <origin xyz="0 0 0.005" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="6.666666666666666e-07" ixy="0" ixz="0" iyy="6.666666666666666e-07" iyz="0" izz="1.0000000000000002e-06"/>
    </inertial>
    <collision><origin xyz="0 0 0.005" rpy="0 0 0"/><geometry><cylinder radius="0.01" length="0.01"/></geometry></collision>
    <visual><origin xyz="0 0 0.005" rpy="0 0 0"/><geometry><cylinder radius="0.01" length="0.01"/></geometry></visual>
  </link>
  <joint name="f1_spread" type="revolute">
    <parent link="palm_link"/><child link="f1_base"/>
    <origin xyz="-0.025 -0.035 0.01" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-0.2" upper="1.8" effort="1.0" velocity="2.0"/>
  </joint>
  <link name="f1_proximal">
    <inertial>
      <origin xyz="0 0 0.035" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="2.166666666666667e-05" ixy="0" ixz="0" iyy="2.166666666666667e-05" iyz="0" izz="2.5e-06"/>
    </inertial>
    <collision><origin xyz="0 0 0.035" rpy="0 0 0"/><geometry><cylinder radius="0.01" length="0.07"/></geometry></collision>
    <visual><origin xyz="0 0 0.035" rpy="0 0 0"/><geometry><cylinder radius="0.01" length="0.07"/></geometry></visual>
  </link>
  <joint name="f1_proximal_joint" type="revolute">
    <parent link="f1_base"/><child link="f1_proximal"/>
    <origin xyz="0 0 0.01" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-0.3" upper="2.0" effort="1.0" velocity="2.0"/>
  </joint>
  <link name="f1_distal">
    <inertial>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <mass value="0.03"/>
      <inertia ixx="6.857500000000001e-06" ixy="0" ixz="0" iyy="6.857500000000001e-06" iyz="0" izz="1.2149999999999996e-06"/>
    </inertial>
    <collision><origin xyz="0 0 0.025" rpy="0 0 0"/><geometry><cylinder radius="0.009" length="0.05"/></geometry></collision>
    <visual><origin xyz="0 0 0.025" rpy="0 0 0"/><geometry><cylinder radius="0.009" length="0.05"/></geometry></visual>
  </link>
  <joint name="f1_distal_joint" type="revolute">
    <parent link="f1_proximal"/><child link="f1_distal"/>
    <origin xyz="0 0 0.07" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-0.3" upper="1.8" effort="1.0" velocity="2.0"/>
  </joint>
  <link name="f2_base">
    <inertial>
      <origin xyz="0 0 0.005" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="6.666666666666666e-07" ixy="0" ixz="0" iyy="6.666666666666666e-07" iyz="0" izz="1.0000000000000002e-06"/>
    </inertial>
    <collision><origin xyz="0 0 0.005" rpy="0 0 0"/><geometry><cylinder radius="0.01" length="0.01"/></geometry></collision>
    <visual><origin xyz="0 0 0.005" rpy="0 0 0"/><geometry><cylinder radius="0.01" length="0.01"/></geometry></visual>
  </link>
  <joint name="f2_spread" type="revolute">
    <parent link="palm_link"/><child link="f2_base"/>
    <origin xyz="0.025 -0.035 0.01" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.2" upper="1.8" effort="1.0" velocity="2.0"/>
  </joint>
  <link name="f2_proximal">
    <inertial>
      <origin xyz="0 0 0.035" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="2.166666666666667e-05" ixy="0" ixz="0" iyy="2.166666666666667e-05" iyz="0" izz="2.5e-06"/>
    </inertial>
    <collision><origin xyz="0 0 0.035" rpy="0 0 0"/><geometry><cylinder radius="0.01" length="0.07"/></geometry></collision>
    <visual><origin xyz="0 0 0.035" rpy="0 0 0"/><geometry><cylinder radius="0.01" length="0.07"/></geometry></visual>
  </link>
  <joint name="f2_proximal_joint" type="revolute">
    <parent link="f2_base"/><child link="f2_proximal"/>
    <origin xyz="0 0 0.01" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-0.3" upper="2.0" effort="1.0" velocity="2.0"/>
  </joint>
  <link name="f2_distal">
    <inertial>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <mass value="0.03"/>
      <inertia ixx="6.857500000000001e-06" ixy="0" ixz="0" iyy="6.857500000000001e-06" iyz="0" izz="1.2149999999999996e-06"/>
    </inertial>
    <collision><origin xyz="0 0 0.025" rpy="0 0 0"/><geometry><cylinder radius="0.009" length="0.05"/></geometry></collision>
    <visual><origin xyz="0 0 0.025" rpy="0 0 0"/><geometry><cylinder radius="0.009" length="0.05"/></geometry></visual>
  </link>
  <joint name="f2_distal_joint" type="revolute">
    <parent link="f2_proximal"/><child link="f2_distal"/>
    <origin xyz="0 0 0.07" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-0.3" upper="1.8" effort="1.0" velocity="2.0"/>
  </joint>
  <link name="t_proximal">
    <inertial>
      <origin xyz="0 0 0.035" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="2.166666666666667e-05" ixy="0" ixz="0" iyy="2.166666666666667e-05" iyz="0" izz="2.5e-06"/>
    </inertial>
    <collision><origin xyz="0 0 0.035" rpy="0 0 0"/><geometry><cylinder radius="0.01" length="0.07"/></geometry></collision>
    <visual><origin xyz="0 0 0.035" rpy="0 0 0"/><geometry><cylinder radius="0.01" length="0.07"/></geometry></visual>
  </link>
  <joint name="t_proximal_joint" type="revolute">
    <parent link="palm_link"/><child link="t_proximal"/>
    <origin xyz="0 0.035 0.02" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.3" upper="2.0" effort="1.0" velocity="2.0"/>
  </joint>
  <link name="t_distal">
    <inertial>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <mass value="0.03"/>
      <inertia ixx="6.857500000000001e-06" ixy="0" ixz="0" iyy="6.857500000000001e-06" iyz="0" izz="1.2149999999999996e-06"/>
    </inertial>
    <collision><origin xyz="0 0 0.025" rpy="0 0 0"/><geometry><cylinder radius="0.009" length="0.05"/></geometry></collision>
    <visual><origin xyz="0 0 0.025" rpy="0 0 0"/><geometry><cylinder radius="0.009" length="0.05"/></geometry></visual>
  </link>
  <joint name="t_distal_joint" type="revolute">
    <parent link="t_proximal"/><child link="t_distal"/>
    <origin xyz="0 0 0.07" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.3" upper="1.8" effort="1.0" velocity="2.0"/>
    <mimic joint="t_proximal_joint" multiplier="0.5" offset="0"/>
  </joint>
</robot>
