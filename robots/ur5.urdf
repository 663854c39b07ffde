<?xml version="1.0"?>
<!--
  The Universal Robots UR5 (CB3) as ROS describes it: the kinematic chain, masses, centres of
  gravity, inertias and joint limits of ROS-Industrial's `ur_description` package
  (github.com/ros-industrial/universal_robot, ur_description/urdf/ur5.urdf.xacro, BSD-3-Clause
  licence), as expanded by xacro in `ur_description/urdf/ur5_robot.urdf` of the
  example-robot-data package (github.com/Gepetto/example-robot-data, pip
  `example-robot-data`, BSD-3-Clause). Written by hand for agebot from those numbers; no mesh
  or other geometry is copied (the links have none), nor the Gazebo and transmission elements.

  Where each number comes from:
  - joint origins: ur5.urdf.xacro's properties, from UR's published DH parameters
    (universal-robots.com, "DH parameters for calculations of kinematics and dynamics", the
    UR5 table): shoulder_height d1 = 0.089159, upper_arm_length a2 = 0.425,
    forearm_length a3 = 0.39225, wrist_2_length d5 = 0.09465, wrist_3_length d6 = 0.0823 m;
    shoulder_offset 0.13585 and elbow_offset 0.1197 m (measured by the package's authors, with
    shoulder_offset - elbow_offset + wrist_1_length = d4 = 0.10915 m), wrist_1_length 0.093 m;
    the rotations of pi/2 between the links are the package's frame choices;
  - masses: UR's table (3.7, 8.393, 2.275, 1.219, 1.219, 0.1879 kg) and the package's 4 kg
    base;
  - centres of gravity and inertias: the package's `cylinder_inertial` approximations, a
    uniform cylinder per link (I_transverse = m (3 r^2 + L^2) / 12, I_axis = m r^2 / 2; the
    shoulder r = 0.06, L = 0.15 m, the arms r = 0.06 m, L = 0.56 and 0.5 m). They are the
    package's numbers, not measured ones (UR publishes no inertias for the CB3 UR5), and the
    three wrist links' are those of a cylinder of radius r = 0.6 m, L = 0.12 m (0.1112 and
    0.2194 kg m² for 1.219 kg), ten times the 0.06 m the other links have: kept as published
    (it is what ROS tools simulate), not corrected;
  - joint limits: the package's (lower/upper +-2 pi, the elbow +-pi; velocity 3.15 and
    3.2 rad/s; effort 150 and 28 N m);
  - tool0: the package's tool flange frame (0.0823 m along wrist_3_link's y, x rotated by
    -pi/2 so that its z points out of the flange, as ROS-Industrial's REP-I0005 asks).
  The package's `ee_link` (an older end-effector frame, massless) and `base` (base_link turned
  by pi about z, massless) are left out: neither carries mass, and with tool0 the only link
  after the last joint, `agebot import` ends the chain at tool0 by default.

  agebot reads it directly (`agebot eval robots/ur5.urdf` with the joint values) or prints its YAML
  (`agebot import robots/ur5.urdf`). robots/ur5.yaml is the same arm in UR's standard DH with
  UR's centres of gravity (other frames, and other inertias).
-->
<robot name="ur5">
  <link name="base_link">
    <inertial>
      <mass value="4.0"/>
      <origin rpy="0 0 0" xyz="0.0 0.0 0.0"/>
      <inertia ixx="0.00443333156" ixy="0.0" ixz="0.0" iyy="0.00443333156" iyz="0.0" izz="0.0072"/>
    </inertial>
  </link>
  <joint name="shoulder_pan_joint" type="revolute">
    <parent link="base_link"/>
    <child link="shoulder_link"/>
    <origin rpy="0.0 0.0 0.0" xyz="0.0 0.0 0.089159"/>
    <axis xyz="0 0 1"/>
    <limit effort="150.0" lower="-6.28318530718" upper="6.28318530718" velocity="3.15"/>
  </joint>
  <link name="shoulder_link">
    <inertial>
      <mass value="3.7"/>
      <origin rpy="0 0 0" xyz="0.0 0.0 0.0"/>
      <inertia ixx="0.010267495893" ixy="0.0" ixz="0.0" iyy="0.010267495893" iyz="0.0" izz="0.00666"/>
    </inertial>
  </link>
  <joint name="shoulder_lift_joint" type="revolute">
    <parent link="shoulder_link"/>
    <child link="upper_arm_link"/>
    <origin rpy="0.0 1.57079632679 0.0" xyz="0.0 0.13585 0.0"/>
    <axis xyz="0 1 0"/>
    <limit effort="150.0" lower="-6.28318530718" upper="6.28318530718" velocity="3.15"/>
  </joint>
  <link name="upper_arm_link">
    <inertial>
      <mass value="8.393"/>
      <origin rpy="0 0 0" xyz="0.0 0.0 0.28"/>
      <inertia ixx="0.22689067591" ixy="0.0" ixz="0.0" iyy="0.22689067591" iyz="0.0" izz="0.0151074"/>
    </inertial>
  </link>
  <joint name="elbow_joint" type="revolute">
    <parent link="upper_arm_link"/>
    <child link="forearm_link"/>
    <origin rpy="0.0 0.0 0.0" xyz="0.0 -0.1197 0.425"/>
    <axis xyz="0 1 0"/>
    <limit effort="150.0" lower="-3.14159265359" upper="3.14159265359" velocity="3.15"/>
  </joint>
  <link name="forearm_link">
    <inertial>
      <mass value="2.275"/>
      <origin rpy="0 0 0" xyz="0.0 0.0 0.25"/>
      <inertia ixx="0.049443313556" ixy="0.0" ixz="0.0" iyy="0.049443313556" iyz="0.0" izz="0.004095"/>
    </inertial>
  </link>
  <joint name="wrist_1_joint" type="revolute">
    <parent link="forearm_link"/>
    <child link="wrist_1_link"/>
    <origin rpy="0.0 1.57079632679 0.0" xyz="0.0 0.0 0.39225"/>
    <axis xyz="0 1 0"/>
    <limit effort="28.0" lower="-6.28318530718" upper="6.28318530718" velocity="3.2"/>
  </joint>
  <link name="wrist_1_link">
    <inertial>
      <mass value="1.219"/>
      <origin rpy="0 0 0" xyz="0.0 0.0 0.0"/>
      <inertia ixx="0.111172755531" ixy="0.0" ixz="0.0" iyy="0.111172755531" iyz="0.0" izz="0.21942"/>
    </inertial>
  </link>
  <joint name="wrist_2_joint" type="revolute">
    <parent link="wrist_1_link"/>
    <child link="wrist_2_link"/>
    <origin rpy="0.0 0.0 0.0" xyz="0.0 0.093 0.0"/>
    <axis xyz="0 0 1"/>
    <limit effort="28.0" lower="-6.28318530718" upper="6.28318530718" velocity="3.2"/>
  </joint>
  <link name="wrist_2_link">
    <inertial>
      <mass value="1.219"/>
      <origin rpy="0 0 0" xyz="0.0 0.0 0.0"/>
      <inertia ixx="0.111172755531" ixy="0.0" ixz="0.0" iyy="0.111172755531" iyz="0.0" izz="0.21942"/>
    </inertial>
  </link>
  <joint name="wrist_3_joint" type="revolute">
    <parent link="wrist_2_link"/>
    <child link="wrist_3_link"/>
    <origin rpy="0.0 0.0 0.0" xyz="0.0 0.0 0.09465"/>
    <axis xyz="0 1 0"/>
    <limit effort="28.0" lower="-6.28318530718" upper="6.28318530718" velocity="3.2"/>
  </joint>
  <link name="wrist_3_link">
    <inertial>
      <mass value="0.1879"/>
      <origin rpy="0 0 0" xyz="0.0 0.0 0.0"/>
      <inertia ixx="0.0171364731454" ixy="0.0" ixz="0.0" iyy="0.0171364731454" iyz="0.0" izz="0.033822"/>
    </inertial>
  </link>
  <joint name="wrist_3_link-tool0_fixed_joint" type="fixed">
    <parent link="wrist_3_link"/>
    <child link="tool0"/>
    <origin rpy="-1.57079632679 0 0" xyz="0 0.0823 0"/>
  </joint>
  <link name="tool0"/>
</robot>
