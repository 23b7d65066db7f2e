<?xml version="1.0"?>
<!-- TurtleBot3 Burger, written for hybridnav from the robot's published dimensions
     (ROBOTIS e-Manual, TurtleBot3 specifications): not a copy of the ROBOTIS URDF.
     base_footprint is on the floor under the wheel axle centre; x forward, z up.
     collision box 0.140 x 0.140 x 0.143 m, centred 0.032 m behind the axle;
     wheel radius 0.033 m, wheel separation 0.160 m, total mass about 1.0 kg;
     LiDAR scan plane 0.182 m above the floor; footprint radius 0.105 m. -->
<robot name="turtlebot3_burger">
  <link name="base_footprint"/>

  <joint name="base_joint" type="fixed">
    <parent link="base_footprint"/>
    <child link="base_link"/>
    <!-- base_link at axle height (the wheel radius) -->
    <origin xyz="0 0 0.033" rpy="0 0 0"/>
  </joint>

  <link name="base_link">
    <visual>
      <origin xyz="-0.032 0 0.0485" rpy="0 0 0"/>
      <geometry><box size="0.140 0.140 0.143"/></geometry>
      <material name="dark"><color rgba="0.2 0.2 0.2 1"/></material>
    </visual>
    <collision>
      <!-- box bottom 0.010 m above the floor, top at 0.153 m -->
      <origin xyz="-0.032 0 0.0485" rpy="0 0 0"/>
      <geometry><box size="0.140 0.140 0.143"/></geometry>
    </collision>
    <inertial>
      <origin xyz="-0.032 0 0.0485" rpy="0 0 0"/>
      <mass value="0.82"/>
      <inertia ixx="0.00279" ixy="0" ixz="0" iyy="0.00279" iyz="0" izz="0.00268"/>
    </inertial>
  </link>

  <joint name="wheel_left_joint" type="continuous">
    <parent link="base_link"/>
    <child link="wheel_left_link"/>
    <origin xyz="0 0.080 0" rpy="-1.5708 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="wheel_left_link">
    <visual>
      <geometry><cylinder radius="0.033" length="0.018"/></geometry>
      <material name="black"><color rgba="0 0 0 1"/></material>
    </visual>
    <collision><geometry><cylinder radius="0.033" length="0.018"/></geometry></collision>
    <inertial>
      <mass value="0.0285"/>
      <inertia ixx="1.1e-05" ixy="0" ixz="0" iyy="1.1e-05" iyz="0" izz="2.0e-05"/>
    </inertial>
  </link>

  <joint name="wheel_right_joint" type="continuous">
    <parent link="base_link"/>
    <child link="wheel_right_link"/>
    <origin xyz="0 -0.080 0" rpy="-1.5708 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="wheel_right_link">
    <visual>
      <geometry><cylinder radius="0.033" length="0.018"/></geometry>
      <material name="black"><color rgba="0 0 0 1"/></material>
    </visual>
    <collision><geometry><cylinder radius="0.033" length="0.018"/></geometry></collision>
    <inertial>
      <mass value="0.0285"/>
      <inertia ixx="1.1e-05" ixy="0" ixz="0" iyy="1.1e-05" iyz="0" izz="2.0e-05"/>
    </inertial>
  </link>

  <!-- caster: a frictionless sphere behind the box keeps the dynamic backend level -->
  <joint name="caster_back_joint" type="fixed">
    <parent link="base_link"/>
    <child link="caster_back_link"/>
    <origin xyz="-0.081 0 -0.023" rpy="0 0 0"/>
  </joint>
  <link name="caster_back_link">
    <collision><geometry><sphere radius="0.010"/></geometry></collision>
    <inertial>
      <mass value="0.005"/>
      <inertia ixx="2e-07" ixy="0" ixz="0" iyy="2e-07" iyz="0" izz="2e-07"/>
    </inertial>
  </link>

  <joint name="scan_joint" type="fixed">
    <parent link="base_link"/>
    <child link="base_scan"/>
    <!-- 0.033 + 0.149 = 0.182 m above the floor, over the box centre -->
    <origin xyz="-0.032 0 0.149" rpy="0 0 0"/>
  </joint>
  <link name="base_scan">
    <visual>
      <geometry><cylinder radius="0.035" length="0.030"/></geometry>
      <material name="grey"><color rgba="0.5 0.5 0.5 1"/></material>
    </visual>
    <inertial>
      <mass value="0.114"/>
      <inertia ixx="1e-05" ixy="0" ixz="0" iyy="1e-05" iyz="0" izz="1e-05"/>
    </inertial>
  </link>
</robot>
