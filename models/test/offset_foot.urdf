<?xml version="1.0"?>
<!-- Test robot of our own (models/README.md, "Test robots"), generated once; edit by hand and keep the README in step. -->
<robot name="offset_foot">
  <link name="base">
    <inertial>
      <origin xyz="0.01 0 -0.01" rpy="0 0 0"/>
      <mass value="30"/>
      <inertia ixx="0.325" ixy="0" ixz="0" iyy="1" iyz="0" izz="1.125"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.6 0.3 0.2"/></geometry>
    </collision>
  </link>
  <link name="battery">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.0018" ixy="0" ixz="0" iyy="0.00936" iyz="0" izz="0.01044"/>
    </inertial>
  </link>
  <link name="imu_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1e-06"/>
      <inertia ixx="1e-06" ixy="1e-06" ixz="1e-06" iyy="1e-06" iyz="1e-06" izz="1e-06"/>
    </inertial>
  </link>
  <link name="LF_HIP">
    <inertial>
      <origin xyz="0.03 0.04 0" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.002316666667" ixy="0" ixz="0" iyy="0.0025" iyz="0" izz="0.002316666667"/>
    </inertial>
    <collision>
      <origin xyz="0.06 0.07 0" rpy="-1.570796327 0 0"/>
      <geometry><cylinder radius="0.05" length="0.06"/></geometry>
    </collision>
  </link>
  <link name="LF_THIGH">
    <inertial>
      <origin xyz="0.004 0.018 -0.09" rpy="0 0 0"/>
      <mass value="2.5"/>
      <inertia ixx="0.019140625" ixy="0" ixz="1e-05" iyy="0.019140625" iyz="0" izz="0.00078125"/>
    </inertial>
    <collision>
      <origin xyz="0 0.025 -0.15" rpy="-2.976443976 0 0"/>
      <geometry><cylinder radius="0.03" length="0.2433105012"/></geometry>
    </collision>
  </link>
  <link name="LF_SHANK">
    <inertial>
      <origin xyz="0 0 -0.135" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.00453375" ixy="0" ixz="0" iyy="0.00453375" iyz="0" izz="6.75e-05"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.1275" rpy="3.141592654 0 0"/>
      <geometry><cylinder radius="0.02" length="0.255"/></geometry>
    </collision>
  </link>
  <link name="LF_FOOT">
    <inertial>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="3.6e-05" ixy="0" ixz="0" iyy="3.6e-05" iyz="0" izz="3.6e-05"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <geometry><sphere radius="0.03"/></geometry>
    </collision>
  </link>
  <link name="RF_HIP">
    <inertial>
      <origin xyz="0.03 -0.04 0" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.002316666667" ixy="0" ixz="0" iyy="0.0025" iyz="0" izz="0.002316666667"/>
    </inertial>
    <collision>
      <origin xyz="0.06 -0.07 0" rpy="1.570796327 0 0"/>
      <geometry><cylinder radius="0.05" length="0.06"/></geometry>
    </collision>
  </link>
  <link name="RF_THIGH">
    <inertial>
      <origin xyz="0.004 -0.018 -0.09" rpy="0 0 0"/>
      <mass value="2.5"/>
      <inertia ixx="0.019140625" ixy="0" ixz="1e-05" iyy="0.019140625" iyz="0" izz="0.00078125"/>
    </inertial>
    <collision>
      <origin xyz="0 -0.025 -0.15" rpy="2.976443976 0 0"/>
      <geometry><cylinder radius="0.03" length="0.2433105012"/></geometry>
    </collision>
  </link>
  <link name="RF_SHANK">
    <inertial>
      <origin xyz="0 0 -0.135" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.00453375" ixy="0" ixz="0" iyy="0.00453375" iyz="0" izz="6.75e-05"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.1275" rpy="3.141592654 0 0"/>
      <geometry><cylinder radius="0.02" length="0.255"/></geometry>
    </collision>
  </link>
  <link name="RF_FOOT">
    <inertial>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="3.6e-05" ixy="0" ixz="0" iyy="3.6e-05" iyz="0" izz="3.6e-05"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <geometry><sphere radius="0.03"/></geometry>
    </collision>
  </link>
  <link name="LH_HIP">
    <inertial>
      <origin xyz="-0.03 0.04 0" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.002316666667" ixy="0" ixz="0" iyy="0.0025" iyz="0" izz="0.002316666667"/>
    </inertial>
    <collision>
      <origin xyz="-0.06 0.07 0" rpy="-1.570796327 0 0"/>
      <geometry><cylinder radius="0.05" length="0.06"/></geometry>
    </collision>
  </link>
  <link name="LH_THIGH">
    <inertial>
      <origin xyz="-0.004 0.018 -0.09" rpy="0 0 0"/>
      <mass value="2.5"/>
      <inertia ixx="0.019140625" ixy="0" ixz="-1e-05" iyy="0.019140625" iyz="0" izz="0.00078125"/>
    </inertial>
    <collision>
      <origin xyz="0 0.025 -0.15" rpy="-2.976443976 0 0"/>
      <geometry><cylinder radius="0.03" length="0.2433105012"/></geometry>
    </collision>
  </link>
  <link name="LH_SHANK">
    <inertial>
      <origin xyz="0 0 -0.135" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.00453375" ixy="0" ixz="0" iyy="0.00453375" iyz="0" izz="6.75e-05"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.1275" rpy="3.141592654 0 0"/>
      <geometry><cylinder radius="0.02" length="0.255"/></geometry>
    </collision>
  </link>
  <link name="LH_FOOT">
    <inertial>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="3.6e-05" ixy="0" ixz="0" iyy="3.6e-05" iyz="0" izz="3.6e-05"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <geometry><sphere radius="0.03"/></geometry>
    </collision>
  </link>
  <link name="RH_HIP">
    <inertial>
      <origin xyz="-0.03 -0.04 0" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.002316666667" ixy="0" ixz="0" iyy="0.0025" iyz="0" izz="0.002316666667"/>
    </inertial>
    <collision>
      <origin xyz="-0.06 -0.07 0" rpy="1.570796327 0 0"/>
      <geometry><cylinder radius="0.05" length="0.06"/></geometry>
    </collision>
  </link>
  <link name="RH_THIGH">
    <inertial>
      <origin xyz="-0.004 -0.018 -0.09" rpy="0 0 0"/>
      <mass value="2.5"/>
      <inertia ixx="0.019140625" ixy="0" ixz="-1e-05" iyy="0.019140625" iyz="0" izz="0.00078125"/>
    </inertial>
    <collision>
      <origin xyz="0 -0.025 -0.15" rpy="2.976443976 0 0"/>
      <geometry><cylinder radius="0.03" length="0.2433105012"/></geometry>
    </collision>
  </link>
  <link name="RH_SHANK">
    <inertial>
      <origin xyz="0 0 -0.135" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.00453375" ixy="0" ixz="0" iyy="0.00453375" iyz="0" izz="6.75e-05"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.1275" rpy="3.141592654 0 0"/>
      <geometry><cylinder radius="0.02" length="0.255"/></geometry>
    </collision>
  </link>
  <link name="RH_FOOT">
    <inertial>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="3.6e-05" ixy="0" ixz="0" iyy="3.6e-05" iyz="0" izz="3.6e-05"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <geometry><sphere radius="0.03"/></geometry>
    </collision>
  </link>
  <joint name="battery_joint" type="fixed">
    <parent link="base"/>
    <child link="battery"/>
    <origin xyz="-0.05 0 -0.05" rpy="0 0 0"/>
  </joint>
  <joint name="imu_link_joint" type="fixed">
    <parent link="base"/>
    <child link="imu_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="LF_HAA" type="revolute">
    <parent link="base"/>
    <child link="LF_HIP"/>
    <origin xyz="0.28 0.11 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.7" upper="0.7" effort="80" velocity="7.5"/>
  </joint>
  <joint name="LF_HFE" type="revolute">
    <parent link="LF_HIP"/>
    <child link="LF_THIGH"/>
    <origin xyz="0.06 0.08 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.8" upper="1.9" effort="80" velocity="7.5"/>
  </joint>
  <joint name="LF_KFE" type="revolute">
    <parent link="LF_THIGH"/>
    <child link="LF_SHANK"/>
    <origin xyz="0 0.05 -0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="-0.15" effort="80" velocity="7.5"/>
  </joint>
  <joint name="LF_SHANK_TO_FOOT" type="fixed">
    <parent link="LF_SHANK"/>
    <child link="LF_FOOT"/>
    <origin xyz="0 0 -0.325" rpy="0 0 0"/>
  </joint>
  <joint name="RF_HAA" type="revolute">
    <parent link="base"/>
    <child link="RF_HIP"/>
    <origin xyz="0.28 -0.11 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.7" upper="0.7" effort="80" velocity="7.5"/>
  </joint>
  <joint name="RF_HFE" type="revolute">
    <parent link="RF_HIP"/>
    <child link="RF_THIGH"/>
    <origin xyz="0.06 -0.08 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.8" upper="1.9" effort="80" velocity="7.5"/>
  </joint>
  <joint name="RF_KFE" type="revolute">
    <parent link="RF_THIGH"/>
    <child link="RF_SHANK"/>
    <origin xyz="0 -0.05 -0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="-0.15" effort="80" velocity="7.5"/>
  </joint>
  <joint name="RF_SHANK_TO_FOOT" type="fixed">
    <parent link="RF_SHANK"/>
    <child link="RF_FOOT"/>
    <origin xyz="0 0 -0.325" rpy="0 0 0"/>
  </joint>
  <joint name="LH_HAA" type="revolute">
    <parent link="base"/>
    <child link="LH_HIP"/>
    <origin xyz="-0.28 0.11 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.7" upper="0.7" effort="80" velocity="7.5"/>
  </joint>
  <joint name="LH_HFE" type="revolute">
    <parent link="LH_HIP"/>
    <child link="LH_THIGH"/>
    <origin xyz="-0.06 0.08 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.9" upper="0.8" effort="80" velocity="7.5"/>
  </joint>
  <joint name="LH_KFE" type="revolute">
    <parent link="LH_THIGH"/>
    <child link="LH_SHANK"/>
    <origin xyz="0 0.05 -0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.15" upper="2.6" effort="80" velocity="7.5"/>
  </joint>
  <joint name="LH_SHANK_TO_FOOT" type="fixed">
    <parent link="LH_SHANK"/>
    <child link="LH_FOOT"/>
    <origin xyz="0 0 -0.325" rpy="0 0 0"/>
  </joint>
  <joint name="RH_HAA" type="revolute">
    <parent link="base"/>
    <child link="RH_HIP"/>
    <origin xyz="-0.28 -0.11 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.7" upper="0.7" effort="80" velocity="7.5"/>
  </joint>
  <joint name="RH_HFE" type="revolute">
    <parent link="RH_HIP"/>
    <child link="RH_THIGH"/>
    <origin xyz="-0.06 -0.08 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.9" upper="0.8" effort="80" velocity="7.5"/>
  </joint>
  <joint name="RH_KFE" type="revolute">
    <parent link="RH_THIGH"/>
    <child link="RH_SHANK"/>
    <origin xyz="0 -0.05 -0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.15" upper="2.6" effort="80" velocity="7.5"/>
  </joint>
  <joint name="RH_SHANK_TO_FOOT" type="fixed">
    <parent link="RH_SHANK"/>
    <child link="RH_FOOT"/>
    <origin xyz="0 0 -0.325" rpy="0 0 0"/>
  </joint>
</robot>
