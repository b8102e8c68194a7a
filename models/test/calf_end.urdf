<?xml version="1.0"?>
<!-- Test robot of our own (models/README.md, "Test robots"), generated once; edit by hand and keep the README in step. -->
<robot name="calf_end">
  <link name="base">
  </link>
  <link name="trunk">
    <inertial>
      <origin xyz="0.008 0.001 0.002" rpy="0 0 0"/>
      <mass value="5.2"/>
      <inertia ixx="0.02257666667" ixy="0.0001" ixz="0.0002" iyy="0.06781666667" iyz="0" izz="0.07990666667"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.38 0.2 0.11"/></geometry>
    </collision>
  </link>
  <link name="imu_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <link name="FL_hip">
    <inertial>
      <origin xyz="0 0.04 0" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.00056" ixy="0" ixz="0" iyy="0.00048" iyz="0" izz="0.00056"/>
    </inertial>
    <collision>
      <origin xyz="0 0.08 0" rpy="-1.570796327 0 0"/>
      <geometry><cylinder radius="0.04" length="0.04"/></geometry>
    </collision>
  </link>
  <link name="FL_thigh">
    <inertial>
      <origin xyz="0.004 0.003 -0.084" rpy="0 0 0"/>
      <mass value="0.9"/>
      <inertia ixx="0.003448125" ixy="0" ixz="1e-05" iyy="0.003448125" iyz="0" izz="0.00028125"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.105" rpy="0 0 0"/>
      <geometry><box size="0.03 0.03 0.21"/></geometry>
    </collision>
  </link>
  <link name="FL_calf">
    <inertial>
      <origin xyz="0 0 -0.0945" rpy="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="0.00074625" ixy="0" ixz="0" iyy="0.00074625" iyz="0" izz="2.25e-05"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.0945" rpy="3.141592654 0 0"/>
      <geometry><cylinder radius="0.012" length="0.189"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 -0.21" rpy="0 0 0"/>
      <geometry><sphere radius="0.02"/></geometry>
    </collision>
  </link>
  <link name="FR_hip">
    <inertial>
      <origin xyz="0 -0.04 0" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.00056" ixy="0" ixz="0" iyy="0.00048" iyz="0" izz="0.00056"/>
    </inertial>
    <collision>
      <origin xyz="0 -0.08 0" rpy="1.570796327 0 0"/>
      <geometry><cylinder radius="0.04" length="0.04"/></geometry>
    </collision>
  </link>
  <link name="FR_thigh">
    <inertial>
      <origin xyz="0.004 -0.003 -0.084" rpy="0 0 0"/>
      <mass value="0.9"/>
      <inertia ixx="0.003448125" ixy="0" ixz="1e-05" iyy="0.003448125" iyz="0" izz="0.00028125"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.105" rpy="0 0 0"/>
      <geometry><box size="0.03 0.03 0.21"/></geometry>
    </collision>
  </link>
  <link name="FR_calf">
    <inertial>
      <origin xyz="0 0 -0.0945" rpy="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="0.00074625" ixy="0" ixz="0" iyy="0.00074625" iyz="0" izz="2.25e-05"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.0945" rpy="3.141592654 0 0"/>
      <geometry><cylinder radius="0.012" length="0.189"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 -0.21" rpy="0 0 0"/>
      <geometry><sphere radius="0.02"/></geometry>
    </collision>
  </link>
  <link name="RL_hip">
    <inertial>
      <origin xyz="0 0.04 0" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.00056" ixy="0" ixz="0" iyy="0.00048" iyz="0" izz="0.00056"/>
    </inertial>
    <collision>
      <origin xyz="0 0.08 0" rpy="-1.570796327 0 0"/>
      <geometry><cylinder radius="0.04" length="0.04"/></geometry>
    </collision>
  </link>
  <link name="RL_thigh">
    <inertial>
      <origin xyz="-0.004 0.003 -0.084" rpy="0 0 0"/>
      <mass value="0.9"/>
      <inertia ixx="0.003448125" ixy="0" ixz="-1e-05" iyy="0.003448125" iyz="0" izz="0.00028125"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.105" rpy="0 0 0"/>
      <geometry><box size="0.03 0.03 0.21"/></geometry>
    </collision>
  </link>
  <link name="RL_calf">
    <inertial>
      <origin xyz="0 0 -0.0945" rpy="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="0.00074625" ixy="0" ixz="0" iyy="0.00074625" iyz="0" izz="2.25e-05"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.0945" rpy="3.141592654 0 0"/>
      <geometry><cylinder radius="0.012" length="0.189"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 -0.21" rpy="0 0 0"/>
      <geometry><sphere radius="0.02"/></geometry>
    </collision>
  </link>
  <link name="RR_hip">
    <inertial>
      <origin xyz="0 -0.04 0" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.00056" ixy="0" ixz="0" iyy="0.00048" iyz="0" izz="0.00056"/>
    </inertial>
    <collision>
      <origin xyz="0 -0.08 0" rpy="1.570796327 0 0"/>
      <geometry><cylinder radius="0.04" length="0.04"/></geometry>
    </collision>
  </link>
  <link name="RR_thigh">
    <inertial>
      <origin xyz="-0.004 -0.003 -0.084" rpy="0 0 0"/>
      <mass value="0.9"/>
      <inertia ixx="0.003448125" ixy="0" ixz="-1e-05" iyy="0.003448125" iyz="0" izz="0.00028125"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.105" rpy="0 0 0"/>
      <geometry><box size="0.03 0.03 0.21"/></geometry>
    </collision>
  </link>
  <link name="RR_calf">
    <inertial>
      <origin xyz="0 0 -0.0945" rpy="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="0.00074625" ixy="0" ixz="0" iyy="0.00074625" iyz="0" izz="2.25e-05"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.0945" rpy="3.141592654 0 0"/>
      <geometry><cylinder radius="0.012" length="0.189"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 -0.21" rpy="0 0 0"/>
      <geometry><sphere radius="0.02"/></geometry>
    </collision>
  </link>
  <joint name="floating_base" type="fixed">
    <parent link="base"/>
    <child link="trunk"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="imu_link_joint" type="fixed">
    <parent link="trunk"/>
    <child link="imu_link"/>
    <origin xyz="-0.02 0 0.01" rpy="0 0 0"/>
  </joint>
  <joint name="FL_hip_joint" type="revolute">
    <parent link="trunk"/>
    <child link="FL_hip"/>
    <origin xyz="0.19 0.05 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.8" upper="0.8" effort="23.7" velocity="30"/>
  </joint>
  <joint name="FL_thigh_joint" type="revolute">
    <parent link="FL_hip"/>
    <child link="FL_thigh"/>
    <origin xyz="0 0.08 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1" upper="3.5" effort="23.7" velocity="30"/>
  </joint>
  <joint name="FL_calf_joint" type="revolute">
    <parent link="FL_thigh"/>
    <child link="FL_calf"/>
    <origin xyz="0 0 -0.21" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.7" upper="-0.9" effort="35.5" velocity="20"/>
  </joint>
  <joint name="FR_hip_joint" type="revolute">
    <parent link="trunk"/>
    <child link="FR_hip"/>
    <origin xyz="0.19 -0.05 0" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-0.8" upper="0.8" effort="23.7" velocity="30"/>
  </joint>
  <joint name="FR_thigh_joint" type="revolute">
    <parent link="FR_hip"/>
    <child link="FR_thigh"/>
    <origin xyz="0 -0.08 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1" upper="3.5" effort="23.7" velocity="30"/>
  </joint>
  <joint name="FR_calf_joint" type="revolute">
    <parent link="FR_thigh"/>
    <child link="FR_calf"/>
    <origin xyz="0 0 -0.21" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.7" upper="-0.9" effort="35.5" velocity="20"/>
  </joint>
  <joint name="RL_hip_joint" type="revolute">
    <parent link="trunk"/>
    <child link="RL_hip"/>
    <origin xyz="-0.19 0.05 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.8" upper="0.8" effort="23.7" velocity="30"/>
  </joint>
  <joint name="RL_thigh_joint" type="revolute">
    <parent link="RL_hip"/>
    <child link="RL_thigh"/>
    <origin xyz="0 0.08 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1" upper="3.5" effort="23.7" velocity="30"/>
  </joint>
  <joint name="RL_calf_joint" type="revolute">
    <parent link="RL_thigh"/>
    <child link="RL_calf"/>
    <origin xyz="0 0 -0.21" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.7" upper="-0.9" effort="35.5" velocity="20"/>
  </joint>
  <joint name="RR_hip_joint" type="revolute">
    <parent link="trunk"/>
    <child link="RR_hip"/>
    <origin xyz="-0.19 -0.05 0" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-0.8" upper="0.8" effort="23.7" velocity="30"/>
  </joint>
  <joint name="RR_thigh_joint" type="revolute">
    <parent link="RR_hip"/>
    <child link="RR_thigh"/>
    <origin xyz="0 -0.08 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1" upper="3.5" effort="23.7" velocity="30"/>
  </joint>
  <joint name="RR_calf_joint" type="revolute">
    <parent link="RR_thigh"/>
    <child link="RR_calf"/>
    <origin xyz="0 0 -0.21" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.7" upper="-0.9" effort="35.5" velocity="20"/>
  </joint>
</robot>
