<?xml version="1.0"?>
<!--
  quadruped_b: a 30 kg electric quadruped of our own design (models/README.md, "The second quadruped"), written
  the way published robots' URDFs are: a dummy root, many fixed sensor and shell frames, joint frames rotated by
  rpy with every joint turning about its frame's z (right legs about -z), upper-case ROS-style names, meshes
  that are not shipped (the trunk and thighs), off-diagonal inertias and COM offsets. Direct-drive knees (no
  spring); front knees bend backwards, hind knees forwards; the hip-swing (HFE) joint sits 0.07 m outward of
  the ab/ad (HAA) axis. Edit by hand and keep models/README.md in step.
-->
<robot name="quadruped_b">
  <material name="grey"><color rgba="0.5 0.5 0.5 1"/></material>

  <!-- Dummy root, as ROS tools want it: no inertia; the mass is in TRUNK. -->
  <link name="base_link"/>
  <link name="TRUNK">
    <inertial>
      <origin xyz="0.012 0.002 -0.008" rpy="0 0 0"/>
      <mass value="15"/>
      <inertia ixx="0.0745" ixy="0.0012" ixz="-0.0045" iyy="0.4745" iyz="0.0008" izz="0.5"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://quadruped_b_description/meshes/trunk.dae"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="package://quadruped_b_description/meshes/trunk.dae"/></geometry>
    </collision>
  </link>
  <link name="imu_link">
    <inertial>
      <mass value="1e-6"/>
      <inertia ixx="1e-6" ixy="1e-6" ixz="1e-6" iyy="1e-6" iyz="1e-6" izz="1e-6"/>
    </inertial>
  </link>
  <link name="battery">
    <inertial>
      <origin xyz="0.01 0 0" rpy="0 0 0"/>
      <mass value="4"/>
      <inertia ixx="0.00453333333" ixy="0" ixz="0.0004" iyy="0.0312" iyz="0" izz="0.0333333333"/>
    </inertial>
  </link>
  <link name="camera_front"/>
  <link name="camera_front_optical"/>
  <link name="camera_rear"/>
  <link name="camera_rear_optical"/>
  <link name="lidar">
    <inertial>
      <origin xyz="0 0 0.035" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.00062" ixy="0" ixz="0" iyy="0.00062" iyz="0" izz="0.00075"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.035" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.07"/></geometry>
    </collision>
  </link>
  <link name="shell_top">
    <inertial>
      <mass value="0"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <link name="hatch"/>
  <link name="tof_down"/>

  <joint name="base_link_to_TRUNK" type="fixed">
    <parent link="base_link"/>
    <child link="TRUNK"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="imu_link_joint" type="fixed">
    <parent link="TRUNK"/>
    <child link="imu_link"/>
    <origin xyz="0 0 0" rpy="3.141592653589793 0 0"/>
  </joint>
  <joint name="battery_joint" type="fixed">
    <parent link="TRUNK"/>
    <child link="battery"/>
    <origin xyz="-0.02 0 -0.035" rpy="0 0 0"/>
  </joint>
  <joint name="camera_front_joint" type="fixed">
    <parent link="TRUNK"/>
    <child link="camera_front"/>
    <origin xyz="0.3 0 0.02" rpy="0 0.261799388 0"/>
  </joint>
  <joint name="camera_front_optical_joint" type="fixed">
    <parent link="camera_front"/>
    <child link="camera_front_optical"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 -1.5707963267948966"/>
  </joint>
  <joint name="camera_rear_joint" type="fixed">
    <parent link="TRUNK"/>
    <child link="camera_rear"/>
    <origin xyz="-0.3 0 0.02" rpy="0 0.261799388 3.141592653589793"/>
  </joint>
  <joint name="camera_rear_optical_joint" type="fixed">
    <parent link="camera_rear"/>
    <child link="camera_rear_optical"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 -1.5707963267948966"/>
  </joint>
  <joint name="lidar_joint" type="fixed">
    <parent link="TRUNK"/>
    <child link="lidar"/>
    <origin xyz="0.2 0 0.07" rpy="0 0 0"/>
  </joint>
  <joint name="shell_top_joint" type="fixed">
    <parent link="TRUNK"/>
    <child link="shell_top"/>
    <origin xyz="0 0 0.07" rpy="0 0 0"/>
  </joint>
  <joint name="hatch_joint" type="fixed">
    <parent link="shell_top"/>
    <child link="hatch"/>
    <origin xyz="-0.1 0 0.005" rpy="0 0 0"/>
  </joint>
  <joint name="tof_down_joint" type="fixed">
    <parent link="TRUNK"/>
    <child link="tof_down"/>
    <origin xyz="0.1 0 -0.07" rpy="0 1.5707963267948966 0"/>
  </joint>

  <link name="LF_HIP">
    <inertial>
      <origin xyz="0 0.04 0.01" rpy="0 0 0"/>
      <mass value="0.9"/>
      <inertia ixx="0.000823" ixy="0" ixz="-2e-05" iyy="0.000911" iyz="5e-05" izz="0.000823"/>
    </inertial>
    <collision>
      <origin xyz="0 0.07 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.045" length="0.06"/></geometry>
    </collision>
  </link>
  <link name="LF_THIGH">
    <inertial>
      <origin xyz="0.09 0 0.012" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.00054" ixy="0.0002" ixz="-0.0001" iyy="0.00652" iyz="0" izz="0.00652"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://quadruped_b_description/meshes/thigh_left.dae"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.125 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="package://quadruped_b_description/meshes/thigh_left.dae" scale="1 1 1"/></geometry>
    </collision>
  </link>
  <link name="LF_SHANK">
    <inertial>
      <origin xyz="0 0.1 0" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.0015794" ixy="-2e-05" ixz="0" iyy="3.375e-05" iyz="0" izz="0.0015794"/>
    </inertial>
    <collision>
      <origin xyz="0 0.12 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.015" length="0.24"/></geometry>
    </collision>
  </link>
  <link name="LF_FOOT">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.075"/>
      <inertia ixx="1.2e-05" ixy="0" ixz="0" iyy="1.2e-05" iyz="0" izz="1.2e-05"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.02"/></geometry>
    </collision>
  </link>
  <link name="RF_HIP">
    <inertial>
      <origin xyz="0 -0.04 0.01" rpy="0 0 0"/>
      <mass value="0.9"/>
      <inertia ixx="0.000823" ixy="0" ixz="-2e-05" iyy="0.000911" iyz="-5e-05" izz="0.000823"/>
    </inertial>
    <collision>
      <origin xyz="0 -0.07 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.045" length="0.06"/></geometry>
    </collision>
  </link>
  <link name="RF_THIGH">
    <inertial>
      <origin xyz="0.09 0 0.012" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.00054" ixy="-0.0002" ixz="-0.0001" iyy="0.00652" iyz="0" izz="0.00652"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://quadruped_b_description/meshes/thigh_right.dae"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.125 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="package://quadruped_b_description/meshes/thigh_right.dae" scale="1 1 1"/></geometry>
    </collision>
  </link>
  <link name="RF_SHANK">
    <inertial>
      <origin xyz="0 -0.1 0" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.0015794" ixy="2e-05" ixz="0" iyy="3.375e-05" iyz="0" izz="0.0015794"/>
    </inertial>
    <collision>
      <origin xyz="0 -0.12 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.015" length="0.24"/></geometry>
    </collision>
  </link>
  <link name="RF_FOOT">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.075"/>
      <inertia ixx="1.2e-05" ixy="0" ixz="0" iyy="1.2e-05" iyz="0" izz="1.2e-05"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.02"/></geometry>
    </collision>
  </link>
  <link name="LH_HIP">
    <inertial>
      <origin xyz="0 -0.04 -0.01" rpy="0 0 0"/>
      <mass value="0.9"/>
      <inertia ixx="0.000823" ixy="0" ixz="-2e-05" iyy="0.000911" iyz="5e-05" izz="0.000823"/>
    </inertial>
    <collision>
      <origin xyz="0 -0.07 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.045" length="0.06"/></geometry>
    </collision>
  </link>
  <link name="LH_THIGH">
    <inertial>
      <origin xyz="0.09 0 0.012" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.00054" ixy="-0.0002" ixz="-0.0001" iyy="0.00652" iyz="0" izz="0.00652"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://quadruped_b_description/meshes/thigh_left.dae"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.125 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="package://quadruped_b_description/meshes/thigh_left.dae" scale="1 1 1"/></geometry>
    </collision>
  </link>
  <link name="LH_SHANK">
    <inertial>
      <origin xyz="0 -0.1 0" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.0015794" ixy="2e-05" ixz="0" iyy="3.375e-05" iyz="0" izz="0.0015794"/>
    </inertial>
    <collision>
      <origin xyz="0 -0.12 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.015" length="0.24"/></geometry>
    </collision>
  </link>
  <link name="LH_FOOT">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.075"/>
      <inertia ixx="1.2e-05" ixy="0" ixz="0" iyy="1.2e-05" iyz="0" izz="1.2e-05"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.02"/></geometry>
    </collision>
  </link>
  <link name="RH_HIP">
    <inertial>
      <origin xyz="0 0.04 -0.01" rpy="0 0 0"/>
      <mass value="0.9"/>
      <inertia ixx="0.000823" ixy="0" ixz="-2e-05" iyy="0.000911" iyz="-5e-05" izz="0.000823"/>
    </inertial>
    <collision>
      <origin xyz="0 0.07 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.045" length="0.06"/></geometry>
    </collision>
  </link>
  <link name="RH_THIGH">
    <inertial>
      <origin xyz="0.09 0 0.012" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.00054" ixy="0.0002" ixz="-0.0001" iyy="0.00652" iyz="0" izz="0.00652"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://quadruped_b_description/meshes/thigh_right.dae"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.125 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="package://quadruped_b_description/meshes/thigh_right.dae" scale="1 1 1"/></geometry>
    </collision>
  </link>
  <link name="RH_SHANK">
    <inertial>
      <origin xyz="0 0.1 0" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.0015794" ixy="-2e-05" ixz="0" iyy="3.375e-05" iyz="0" izz="0.0015794"/>
    </inertial>
    <collision>
      <origin xyz="0 0.12 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.015" length="0.24"/></geometry>
    </collision>
  </link>
  <link name="RH_FOOT">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.075"/>
      <inertia ixx="1.2e-05" ixy="0" ixz="0" iyy="1.2e-05" iyz="0" izz="1.2e-05"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.02"/></geometry>
    </collision>
  </link>

  <joint name="LF_HAA" type="revolute">
    <parent link="TRUNK"/>
    <child link="LF_HIP"/>
    <origin xyz="0.28 0.08 0" rpy="0 1.5707963267948966 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.3" upper="0.7" effort="50" velocity="25"/>
    <dynamics damping="0.0" friction="0.0"/>
  </joint>
  <joint name="LF_HFE" type="revolute">
    <parent link="LF_HIP"/>
    <child link="LF_THIGH"/>
    <origin xyz="0 0.07 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="2.2" effort="50" velocity="25"/>
    <dynamics damping="0.0" friction="0.0"/>
  </joint>
  <joint name="LF_KFE" type="revolute">
    <parent link="LF_THIGH"/>
    <child link="LF_SHANK"/>
    <origin xyz="0.25 0 0" rpy="0 0 -1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6" upper="-0.15" effort="80" velocity="20"/>
    <dynamics damping="0.0" friction="0.0"/>
  </joint>
  <joint name="LF_FOOT_FIXED" type="fixed">
    <parent link="LF_SHANK"/>
    <child link="LF_FOOT"/>
    <origin xyz="0 0.25 0" rpy="0 0 0"/>
  </joint>
  <joint name="RF_HAA" type="revolute">
    <parent link="TRUNK"/>
    <child link="RF_HIP"/>
    <origin xyz="0.28 -0.08 0" rpy="0 1.5707963267948966 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-0.3" upper="0.7" effort="50" velocity="25"/>
    <dynamics damping="0.0" friction="0.0"/>
  </joint>
  <joint name="RF_HFE" type="revolute">
    <parent link="RF_HIP"/>
    <child link="RF_THIGH"/>
    <origin xyz="0 -0.07 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-1" upper="2.2" effort="50" velocity="25"/>
    <dynamics damping="0.0" friction="0.0"/>
  </joint>
  <joint name="RF_KFE" type="revolute">
    <parent link="RF_THIGH"/>
    <child link="RF_SHANK"/>
    <origin xyz="0.25 0 0" rpy="0 0 1.5707963267948966"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-2.6" upper="-0.15" effort="80" velocity="20"/>
    <dynamics damping="0.0" friction="0.0"/>
  </joint>
  <joint name="RF_FOOT_FIXED" type="fixed">
    <parent link="RF_SHANK"/>
    <child link="RF_FOOT"/>
    <origin xyz="0 -0.25 0" rpy="0 0 0"/>
  </joint>
  <joint name="LH_HAA" type="revolute">
    <parent link="TRUNK"/>
    <child link="LH_HIP"/>
    <origin xyz="-0.28 0.08 0" rpy="0 -1.5707963267948966 3.141592653589793"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.3" upper="0.7" effort="50" velocity="25"/>
    <dynamics damping="0.0" friction="0.0"/>
  </joint>
  <joint name="LH_HFE" type="revolute">
    <parent link="LH_HIP"/>
    <child link="LH_THIGH"/>
    <origin xyz="0 -0.07 0" rpy="1.5707963267948966 3.141592653589793 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.2" upper="1" effort="50" velocity="25"/>
    <dynamics damping="0.0" friction="0.0"/>
  </joint>
  <joint name="LH_KFE" type="revolute">
    <parent link="LH_THIGH"/>
    <child link="LH_SHANK"/>
    <origin xyz="0.25 0 0" rpy="0 0 1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.15" upper="2.6" effort="80" velocity="20"/>
    <dynamics damping="0.0" friction="0.0"/>
  </joint>
  <joint name="LH_FOOT_FIXED" type="fixed">
    <parent link="LH_SHANK"/>
    <child link="LH_FOOT"/>
    <origin xyz="0 -0.25 0" rpy="0 0 0"/>
  </joint>
  <joint name="RH_HAA" type="revolute">
    <parent link="TRUNK"/>
    <child link="RH_HIP"/>
    <origin xyz="-0.28 -0.08 0" rpy="0 -1.5707963267948966 3.141592653589793"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-0.3" upper="0.7" effort="50" velocity="25"/>
    <dynamics damping="0.0" friction="0.0"/>
  </joint>
  <joint name="RH_HFE" type="revolute">
    <parent link="RH_HIP"/>
    <child link="RH_THIGH"/>
    <origin xyz="0 0.07 0" rpy="1.5707963267948966 0 3.141592653589793"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-2.2" upper="1" effort="50" velocity="25"/>
    <dynamics damping="0.0" friction="0.0"/>
  </joint>
  <joint name="RH_KFE" type="revolute">
    <parent link="RH_THIGH"/>
    <child link="RH_SHANK"/>
    <origin xyz="0.25 0 0" rpy="0 0 -1.5707963267948966"/>
    <axis xyz="0 0 -1"/>
    <limit lower="0.15" upper="2.6" effort="80" velocity="20"/>
    <dynamics damping="0.0" friction="0.0"/>
  </joint>
  <joint name="RH_FOOT_FIXED" type="fixed">
    <parent link="RH_SHANK"/>
    <child link="RH_FOOT"/>
    <origin xyz="0 0.25 0" rpy="0 0 0"/>
  </joint>

  <link name="handle_front">
    <inertial>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <mass value="0.25"/>
      <inertia ixx="0.00054" ixy="0" ixz="1e-05" iyy="1.25e-05" iyz="0" izz="0.00054"/>
    </inertial>
  </link>
  <link name="handle_rear">
    <inertial>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <mass value="0.25"/>
      <inertia ixx="0.00054" ixy="0" ixz="1e-05" iyy="1.25e-05" iyz="0" izz="0.00054"/>
    </inertial>
  </link>
  <joint name="handle_front_joint" type="fixed">
    <parent link="TRUNK"/>
    <child link="handle_front"/>
    <origin xyz="0.15 0 0.07" rpy="0 0 0"/>
  </joint>
  <joint name="handle_rear_joint" type="fixed">
    <parent link="TRUNK"/>
    <child link="handle_rear"/>
    <origin xyz="-0.15 0 0.07" rpy="0 0 0"/>
  </joint>

  <transmission name="LF_KFE_TRANSMISSION">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="LF_KFE"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="LF_KFE_MOTOR"><mechanicalReduction>1</mechanicalReduction></actuator>
  </transmission>
  <gazebo reference="LF_FOOT">
    <mu1>0.8</mu1>
    <mu2>0.8</mu2>
  </gazebo>
</robot>
