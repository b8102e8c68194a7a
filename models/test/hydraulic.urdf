<?xml version="1.0"?>
<!-- Test robot of our own (models/README.md, "Test robots"), generated once; edit by hand and keep the README in step. -->
<robot name="hydraulic">
  <link name="trunk">
    <inertial>
      <origin xyz="0.02 0.004 -0.01" rpy="0 0 0"/>
      <mass value="52"/>
      <inertia ixx="0.8666666667" ixy="0.05" ixz="-0.2" iyy="3.683333333" iyz="0.01" izz="4.203333333"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.9 0.4 0.2"/></geometry>
    </collision>
  </link>
  <link name="lidar">
    <inertial>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.0008266666667" ixy="0" ixz="0" iyy="0.0008266666667" iyz="0" izz="0.001"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.005" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.07"/></geometry>
    </collision>
  </link>
  <link name="pump">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="2.6"/>
      <inertia ixx="0.00975" ixy="0" ixz="0" iyy="0.01354166667" iyz="0" izz="0.01354166667"/>
    </inertial>
  </link>
  <link name="imu">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1e-06"/>
      <inertia ixx="1e-06" ixy="1e-06" ixz="1e-06" iyy="1e-06" iyz="1e-06" izz="1e-06"/>
    </inertial>
  </link>
  <link name="camera_front">
  </link>
  <link name="camera_rear">
  </link>
  <link name="gps">
  </link>
  <link name="handle">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <link name="camera_front_optical">
  </link>
  <link name="lf_hipassembly">
    <inertial>
      <origin xyz="0.04 0 0" rpy="0 0 0"/>
      <mass value="2.9"/>
      <inertia ixx="0.004156666667" ixy="0" ixz="0" iyy="0.00522" iyz="0" izz="0.004156666667"/>
    </inertial>
    <collision>
      <origin xyz="0.04 0 0" rpy="1.570796327 0 1.570796327"/>
      <geometry><cylinder radius="0.06" length="0.08"/></geometry>
    </collision>
  </link>
  <link name="lf_upperleg">
    <inertial>
      <origin xyz="0.004 0.003 -0.1225" rpy="0 0 0"/>
      <mass value="3.5"/>
      <inertia ixx="0.03627604167" ixy="0" ixz="1e-05" iyy="0.03627604167" iyz="0" izz="0.00109375"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.1925" rpy="3.141592654 0 0"/>
      <geometry><cylinder radius="0.04" length="0.315"/></geometry>
    </collision>
  </link>
  <link name="lf_lowerleg">
    <inertial>
      <origin xyz="0 0 -0.1575" rpy="0 0 0"/>
      <mass value="0.9"/>
      <inertia ixx="0.009238125" ixy="0" ixz="0" iyy="0.009238125" iyz="0" izz="0.00010125"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.175" rpy="3.141592654 0 0"/>
      <geometry><cylinder radius="0.02" length="0.35"/></geometry>
    </collision>
  </link>
  <link name="lf_foot">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="2.5e-05" ixy="0" ixz="0" iyy="2.5e-05" iyz="0" izz="2.5e-05"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.025"/></geometry>
    </collision>
  </link>
  <link name="rf_hipassembly">
    <inertial>
      <origin xyz="0.04 0 0" rpy="0 0 0"/>
      <mass value="2.9"/>
      <inertia ixx="0.004156666667" ixy="0" ixz="0" iyy="0.00522" iyz="0" izz="0.004156666667"/>
    </inertial>
    <collision>
      <origin xyz="0.04 0 0" rpy="1.570796327 0 1.570796327"/>
      <geometry><cylinder radius="0.06" length="0.08"/></geometry>
    </collision>
  </link>
  <link name="rf_upperleg">
    <inertial>
      <origin xyz="0.004 -0.003 -0.1225" rpy="0 0 0"/>
      <mass value="3.5"/>
      <inertia ixx="0.03627604167" ixy="0" ixz="1e-05" iyy="0.03627604167" iyz="0" izz="0.00109375"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.1925" rpy="3.141592654 0 0"/>
      <geometry><cylinder radius="0.04" length="0.315"/></geometry>
    </collision>
  </link>
  <link name="rf_lowerleg">
    <inertial>
      <origin xyz="0 0 -0.1575" rpy="0 0 0"/>
      <mass value="0.9"/>
      <inertia ixx="0.009238125" ixy="0" ixz="0" iyy="0.009238125" iyz="0" izz="0.00010125"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.175" rpy="3.141592654 0 0"/>
      <geometry><cylinder radius="0.02" length="0.35"/></geometry>
    </collision>
  </link>
  <link name="rf_foot">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="2.5e-05" ixy="0" ixz="0" iyy="2.5e-05" iyz="0" izz="2.5e-05"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.025"/></geometry>
    </collision>
  </link>
  <link name="lh_hipassembly">
    <inertial>
      <origin xyz="-0.04 0 0" rpy="0 0 0"/>
      <mass value="2.9"/>
      <inertia ixx="0.004156666667" ixy="0" ixz="0" iyy="0.00522" iyz="0" izz="0.004156666667"/>
    </inertial>
    <collision>
      <origin xyz="-0.04 0 0" rpy="-1.570796327 0 1.570796327"/>
      <geometry><cylinder radius="0.06" length="0.08"/></geometry>
    </collision>
  </link>
  <link name="lh_upperleg">
    <inertial>
      <origin xyz="-0.004 0.003 -0.1225" rpy="0 0 0"/>
      <mass value="3.5"/>
      <inertia ixx="0.03627604167" ixy="0" ixz="-1e-05" iyy="0.03627604167" iyz="0" izz="0.00109375"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.1925" rpy="3.141592654 0 0"/>
      <geometry><cylinder radius="0.04" length="0.315"/></geometry>
    </collision>
  </link>
  <link name="lh_lowerleg">
    <inertial>
      <origin xyz="0 0 -0.1575" rpy="0 0 0"/>
      <mass value="0.9"/>
      <inertia ixx="0.009238125" ixy="0" ixz="0" iyy="0.009238125" iyz="0" izz="0.00010125"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.175" rpy="3.141592654 0 0"/>
      <geometry><cylinder radius="0.02" length="0.35"/></geometry>
    </collision>
  </link>
  <link name="lh_foot">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="2.5e-05" ixy="0" ixz="0" iyy="2.5e-05" iyz="0" izz="2.5e-05"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.025"/></geometry>
    </collision>
  </link>
  <link name="rh_hipassembly">
    <inertial>
      <origin xyz="-0.04 0 0" rpy="0 0 0"/>
      <mass value="2.9"/>
      <inertia ixx="0.004156666667" ixy="0" ixz="0" iyy="0.00522" iyz="0" izz="0.004156666667"/>
    </inertial>
    <collision>
      <origin xyz="-0.04 0 0" rpy="-1.570796327 0 1.570796327"/>
      <geometry><cylinder radius="0.06" length="0.08"/></geometry>
    </collision>
  </link>
  <link name="rh_upperleg">
    <inertial>
      <origin xyz="-0.004 -0.003 -0.1225" rpy="0 0 0"/>
      <mass value="3.5"/>
      <inertia ixx="0.03627604167" ixy="0" ixz="-1e-05" iyy="0.03627604167" iyz="0" izz="0.00109375"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.1925" rpy="3.141592654 0 0"/>
      <geometry><cylinder radius="0.04" length="0.315"/></geometry>
    </collision>
  </link>
  <link name="rh_lowerleg">
    <inertial>
      <origin xyz="0 0 -0.1575" rpy="0 0 0"/>
      <mass value="0.9"/>
      <inertia ixx="0.009238125" ixy="0" ixz="0" iyy="0.009238125" iyz="0" izz="0.00010125"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.175" rpy="3.141592654 0 0"/>
      <geometry><cylinder radius="0.02" length="0.35"/></geometry>
    </collision>
  </link>
  <link name="rh_foot">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="2.5e-05" ixy="0" ixz="0" iyy="2.5e-05" iyz="0" izz="2.5e-05"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.025"/></geometry>
    </collision>
  </link>
  <joint name="lidar_joint" type="fixed">
    <parent link="trunk"/>
    <child link="lidar"/>
    <origin xyz="0.3 0 0.14" rpy="0 0 0"/>
  </joint>
  <joint name="pump_joint" type="fixed">
    <parent link="trunk"/>
    <child link="pump"/>
    <origin xyz="-0.1 0 -0.02" rpy="0 0 0"/>
  </joint>
  <joint name="imu_joint" type="fixed">
    <parent link="trunk"/>
    <child link="imu"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="camera_front_joint" type="fixed">
    <parent link="trunk"/>
    <child link="camera_front"/>
    <origin xyz="0.45 0 0.05" rpy="0 0 0"/>
  </joint>
  <joint name="camera_rear_joint" type="fixed">
    <parent link="trunk"/>
    <child link="camera_rear"/>
    <origin xyz="-0.45 0 0.05" rpy="0 0 0"/>
  </joint>
  <joint name="gps_joint" type="fixed">
    <parent link="trunk"/>
    <child link="gps"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
  </joint>
  <joint name="handle_joint" type="fixed">
    <parent link="trunk"/>
    <child link="handle"/>
    <origin xyz="0 0 0.12" rpy="0 0 0"/>
  </joint>
  <joint name="camera_front_optical_joint" type="fixed">
    <parent link="camera_front"/>
    <child link="camera_front_optical"/>
    <origin xyz="0 0 0" rpy="-1.570796327 0 -1.570796327"/>
  </joint>
  <joint name="lf_haa_joint" type="revolute">
    <parent link="trunk"/>
    <child link="lf_hipassembly"/>
    <origin xyz="0.37 0.21 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.7" upper="0.7" effort="150" velocity="12"/>
  </joint>
  <joint name="lf_hfe_joint" type="revolute">
    <parent link="lf_hipassembly"/>
    <child link="lf_upperleg"/>
    <origin xyz="0.08 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.9" upper="1.7" effort="150" velocity="12"/>
  </joint>
  <joint name="lf_kfe_joint" type="revolute">
    <parent link="lf_upperleg"/>
    <child link="lf_lowerleg"/>
    <origin xyz="0 0 -0.35" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.4" upper="-0.35" effort="150" velocity="12"/>
  </joint>
  <joint name="lf_foot_joint" type="fixed">
    <parent link="lf_lowerleg"/>
    <child link="lf_foot"/>
    <origin xyz="0 0 -0.35" rpy="0 0 0"/>
  </joint>
  <joint name="rf_haa_joint" type="revolute">
    <parent link="trunk"/>
    <child link="rf_hipassembly"/>
    <origin xyz="0.37 -0.21 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.7" upper="0.7" effort="150" velocity="12"/>
  </joint>
  <joint name="rf_hfe_joint" type="revolute">
    <parent link="rf_hipassembly"/>
    <child link="rf_upperleg"/>
    <origin xyz="0.08 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.9" upper="1.7" effort="150" velocity="12"/>
  </joint>
  <joint name="rf_kfe_joint" type="revolute">
    <parent link="rf_upperleg"/>
    <child link="rf_lowerleg"/>
    <origin xyz="0 0 -0.35" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.4" upper="-0.35" effort="150" velocity="12"/>
  </joint>
  <joint name="rf_foot_joint" type="fixed">
    <parent link="rf_lowerleg"/>
    <child link="rf_foot"/>
    <origin xyz="0 0 -0.35" rpy="0 0 0"/>
  </joint>
  <joint name="lh_haa_joint" type="revolute">
    <parent link="trunk"/>
    <child link="lh_hipassembly"/>
    <origin xyz="-0.37 0.21 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.7" upper="0.7" effort="150" velocity="12"/>
  </joint>
  <joint name="lh_hfe_joint" type="revolute">
    <parent link="lh_hipassembly"/>
    <child link="lh_upperleg"/>
    <origin xyz="-0.08 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.7" upper="0.9" effort="150" velocity="12"/>
  </joint>
  <joint name="lh_kfe_joint" type="revolute">
    <parent link="lh_upperleg"/>
    <child link="lh_lowerleg"/>
    <origin xyz="0 0 -0.35" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.35" upper="2.4" effort="150" velocity="12"/>
  </joint>
  <joint name="lh_foot_joint" type="fixed">
    <parent link="lh_lowerleg"/>
    <child link="lh_foot"/>
    <origin xyz="0 0 -0.35" rpy="0 0 0"/>
  </joint>
  <joint name="rh_haa_joint" type="revolute">
    <parent link="trunk"/>
    <child link="rh_hipassembly"/>
    <origin xyz="-0.37 -0.21 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.7" upper="0.7" effort="150" velocity="12"/>
  </joint>
  <joint name="rh_hfe_joint" type="revolute">
    <parent link="rh_hipassembly"/>
    <child link="rh_upperleg"/>
    <origin xyz="-0.08 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.7" upper="0.9" effort="150" velocity="12"/>
  </joint>
  <joint name="rh_kfe_joint" type="revolute">
    <parent link="rh_upperleg"/>
    <child link="rh_lowerleg"/>
    <origin xyz="0 0 -0.35" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.35" upper="2.4" effort="150" velocity="12"/>
  </joint>
  <joint name="rh_foot_joint" type="fixed">
    <parent link="rh_lowerleg"/>
    <child link="rh_foot"/>
    <origin xyz="0 0 -0.35" rpy="0 0 0"/>
  </joint>
</robot>
