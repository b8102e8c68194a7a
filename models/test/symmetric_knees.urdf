<?xml version="1.0"?>
<!-- Test robot of our own (models/README.md, "Test robots"), generated once; edit by hand and keep the README in step. -->
<robot name="symmetric_knees">
  <link name="base_link">
  </link>
  <link name="body">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="6"/>
      <inertia ixx="0.0178" ixy="0" ixz="0" iyy="0.10625" iyz="0" izz="0.11405"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.45 0.16 0.1"/></geometry>
    </collision>
  </link>
  <link name="imu">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1e-06"/>
      <inertia ixx="1e-06" ixy="1e-06" ixz="1e-06" iyy="1e-06" iyz="1e-06" izz="1e-06"/>
    </inertial>
  </link>
  <link name="camera">
  </link>
  <link name="FL_hip">
    <inertial>
      <origin xyz="0.03343677712 -0.01034320723 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.0002529326742" ixy="2.5644179e-05" ixz="0" iyy="0.0003279006592" iyz="0" izz="0.0003358333333"/>
    </inertial>
    <collision>
      <origin xyz="0.06687355424 -0.02068641447 0" rpy="0 -1.570796327 0"/>
      <geometry><cylinder radius="0.035" length="0.04"/></geometry>
    </collision>
  </link>
  <link name="FL_thigh">
    <inertial>
      <origin xyz="0.05459678373 0.05861050423 0.003" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.00107566628" ixy="-0.0007844136497" ixz="0" iyy="0.0008253753864" iyz="0" izz="0.001744791667"/>
    </inertial>
    <collision>
      <origin xyz="0.06442176872 0.07648421873 0" rpy="-1.570796327 0 -0.7"/>
      <geometry><cylinder radius="0.02" length="0.14"/></geometry>
    </collision>
  </link>
  <link name="FL_calf">
    <inertial>
      <origin xyz="-0.03504765081 0.08289548946 0" rpy="0 0 0"/>
      <mass value="0.12"/>
      <inertia ixx="0.0003471149567" ixy="0.0001410501414" ixz="0" iyy="7.313504327e-05" iyz="0" izz="0.00040675"/>
    </inertial>
    <collision>
      <origin xyz="-0.03699474252 0.08750079443 0" rpy="-1.570796327 0 0.4"/>
      <geometry><cylinder radius="0.012" length="0.15"/></geometry>
    </collision>
  </link>
  <link name="FL_foot">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.03"/>
      <inertia ixx="3.888e-06" ixy="0" ixz="0" iyy="3.888e-06" iyz="0" izz="3.888e-06"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.018"/></geometry>
    </collision>
  </link>
  <link name="FR_hip">
    <inertial>
      <origin xyz="-0.03343677712 0.01034320723 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.0002529326742" ixy="2.5644179e-05" ixz="0" iyy="0.0003279006592" iyz="0" izz="0.0003358333333"/>
    </inertial>
    <collision>
      <origin xyz="-0.06687355424 0.02068641447 0" rpy="0 1.570796327 0"/>
      <geometry><cylinder radius="0.035" length="0.04"/></geometry>
    </collision>
  </link>
  <link name="FR_thigh">
    <inertial>
      <origin xyz="0.05459678373 -0.05861050423 0.003" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.00107566628" ixy="0.0007844136497" ixz="0" iyy="0.0008253753864" iyz="0" izz="0.001744791667"/>
    </inertial>
    <collision>
      <origin xyz="0.06442176872 -0.07648421873 0" rpy="1.570796327 0 0.7"/>
      <geometry><cylinder radius="0.02" length="0.14"/></geometry>
    </collision>
  </link>
  <link name="FR_calf">
    <inertial>
      <origin xyz="0.03504765081 -0.08289548946 0" rpy="0 0 0"/>
      <mass value="0.12"/>
      <inertia ixx="0.0003471149567" ixy="0.0001410501414" ixz="0" iyy="7.313504327e-05" iyz="0" izz="0.00040675"/>
    </inertial>
    <collision>
      <origin xyz="0.03699474252 -0.08750079443 0" rpy="1.570796327 0 0.4"/>
      <geometry><cylinder radius="0.012" length="0.15"/></geometry>
    </collision>
  </link>
  <link name="FR_foot">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.03"/>
      <inertia ixx="3.888e-06" ixy="0" ixz="0" iyy="3.888e-06" iyz="0" izz="3.888e-06"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.018"/></geometry>
    </collision>
  </link>
  <link name="RL_hip">
    <inertial>
      <origin xyz="0.03343677712 0.01034320723 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.0002529326742" ixy="-2.5644179e-05" ixz="0" iyy="0.0003279006592" iyz="0" izz="0.0003358333333"/>
    </inertial>
    <collision>
      <origin xyz="0.06687355424 0.02068641447 0" rpy="0 -1.570796327 0"/>
      <geometry><cylinder radius="0.035" length="0.04"/></geometry>
    </collision>
  </link>
  <link name="RL_thigh">
    <inertial>
      <origin xyz="0.04847804623 0.06376424573 0.003" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.001095375275" ixy="-0.0007810143068" ixz="0" iyy="0.0008056663918" iyz="0" izz="0.001744791667"/>
    </inertial>
    <collision>
      <origin xyz="0.06442176872 0.07648421873 0" rpy="-1.570796327 0 -0.7"/>
      <geometry><cylinder radius="0.02" length="0.14"/></geometry>
    </collision>
  </link>
  <link name="RL_calf">
    <inertial>
      <origin xyz="-0.03504765081 0.08289548946 0" rpy="0 0 0"/>
      <mass value="0.12"/>
      <inertia ixx="0.0003471149567" ixy="0.0001410501414" ixz="0" iyy="7.313504327e-05" iyz="0" izz="0.00040675"/>
    </inertial>
    <collision>
      <origin xyz="-0.03699474252 0.08750079443 0" rpy="-1.570796327 0 0.4"/>
      <geometry><cylinder radius="0.012" length="0.15"/></geometry>
    </collision>
  </link>
  <link name="RL_foot">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.03"/>
      <inertia ixx="3.888e-06" ixy="0" ixz="0" iyy="3.888e-06" iyz="0" izz="3.888e-06"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.018"/></geometry>
    </collision>
  </link>
  <link name="RR_hip">
    <inertial>
      <origin xyz="-0.03343677712 -0.01034320723 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.0002529326742" ixy="-2.5644179e-05" ixz="0" iyy="0.0003279006592" iyz="0" izz="0.0003358333333"/>
    </inertial>
    <collision>
      <origin xyz="-0.06687355424 -0.02068641447 0" rpy="0 1.570796327 0"/>
      <geometry><cylinder radius="0.035" length="0.04"/></geometry>
    </collision>
  </link>
  <link name="RR_thigh">
    <inertial>
      <origin xyz="0.04847804623 -0.06376424573 0.003" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.001095375275" ixy="0.0007810143068" ixz="0" iyy="0.0008056663918" iyz="0" izz="0.001744791667"/>
    </inertial>
    <collision>
      <origin xyz="0.06442176872 -0.07648421873 0" rpy="1.570796327 0 0.7"/>
      <geometry><cylinder radius="0.02" length="0.14"/></geometry>
    </collision>
  </link>
  <link name="RR_calf">
    <inertial>
      <origin xyz="0.03504765081 -0.08289548946 0" rpy="0 0 0"/>
      <mass value="0.12"/>
      <inertia ixx="0.0003471149567" ixy="0.0001410501414" ixz="0" iyy="7.313504327e-05" iyz="0" izz="0.00040675"/>
    </inertial>
    <collision>
      <origin xyz="0.03699474252 -0.08750079443 0" rpy="1.570796327 0 0.4"/>
      <geometry><cylinder radius="0.012" length="0.15"/></geometry>
    </collision>
  </link>
  <link name="RR_foot">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.03"/>
      <inertia ixx="3.888e-06" ixy="0" ixz="0" iyy="3.888e-06" iyz="0" izz="3.888e-06"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.018"/></geometry>
    </collision>
  </link>
  <joint name="base_to_body" type="fixed">
    <parent link="base_link"/>
    <child link="body"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="imu_joint" type="fixed">
    <parent link="body"/>
    <child link="imu"/>
    <origin xyz="0 0 0.02" rpy="0 0 0"/>
  </joint>
  <joint name="camera_joint" type="fixed">
    <parent link="body"/>
    <child link="camera"/>
    <origin xyz="0.22 0 0.02" rpy="0 0 0"/>
  </joint>
  <joint name="FL_hip_joint" type="revolute">
    <parent link="body"/>
    <child link="FL_hip"/>
    <origin xyz="0.2 0.06 0" rpy="1.570796327 -0.3 1.570796327"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.8" upper="0.8" effort="12" velocity="30"/>
  </joint>
  <joint name="FL_thigh_joint" type="revolute">
    <parent link="FL_hip"/>
    <child link="FL_thigh"/>
    <origin xyz="0.06687355424 -0.02068641447 0" rpy="-1.570796327 -0.8707963268 -1.870796327"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592654" upper="3.141592654" effort="12" velocity="30"/>
  </joint>
  <joint name="FL_calf_joint" type="revolute">
    <parent link="FL_thigh"/>
    <child link="FL_calf"/>
    <origin xyz="0.1288435374 0.1529684375 0" rpy="0 0 -1.1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592654" upper="3.141592654" effort="12" velocity="30"/>
  </joint>
  <joint name="FL_foot_fixed" type="fixed">
    <parent link="FL_calf"/>
    <child link="FL_foot"/>
    <origin xyz="-0.07788366846 0.1842121988 0" rpy="1.570796327 0 0.4"/>
  </joint>
  <joint name="FR_hip_joint" type="revolute">
    <parent link="body"/>
    <child link="FR_hip"/>
    <origin xyz="0.2 -0.06 0" rpy="-1.570796327 0.3 1.570796327"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.8" upper="0.8" effort="12" velocity="30"/>
  </joint>
  <joint name="FR_thigh_joint" type="revolute">
    <parent link="FR_hip"/>
    <child link="FR_thigh"/>
    <origin xyz="-0.06687355424 0.02068641447 0" rpy="-1.570796327 0.8707963268 1.270796327"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592654" upper="3.141592654" effort="12" velocity="30"/>
  </joint>
  <joint name="FR_calf_joint" type="revolute">
    <parent link="FR_thigh"/>
    <child link="FR_calf"/>
    <origin xyz="0.1288435374 -0.1529684375 0" rpy="0 0 0.3"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592654" upper="3.141592654" effort="12" velocity="30"/>
  </joint>
  <joint name="FR_foot_fixed" type="fixed">
    <parent link="FR_calf"/>
    <child link="FR_foot"/>
    <origin xyz="0.07788366846 -0.1842121988 0" rpy="-1.570796327 0 0.4"/>
  </joint>
  <joint name="RL_hip_joint" type="revolute">
    <parent link="body"/>
    <child link="RL_hip"/>
    <origin xyz="-0.2 0.06 0" rpy="1.570796327 0.3 1.570796327"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.8" upper="0.8" effort="12" velocity="30"/>
  </joint>
  <joint name="RL_thigh_joint" type="revolute">
    <parent link="RL_hip"/>
    <child link="RL_thigh"/>
    <origin xyz="0.06687355424 0.02068641447 0" rpy="-1.570796327 -0.8707963268 -1.270796327"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592654" upper="3.141592654" effort="12" velocity="30"/>
  </joint>
  <joint name="RL_calf_joint" type="revolute">
    <parent link="RL_thigh"/>
    <child link="RL_calf"/>
    <origin xyz="0.1288435374 0.1529684375 0" rpy="0 0 -1.1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592654" upper="3.141592654" effort="12" velocity="30"/>
  </joint>
  <joint name="RL_foot_fixed" type="fixed">
    <parent link="RL_calf"/>
    <child link="RL_foot"/>
    <origin xyz="-0.07788366846 0.1842121988 0" rpy="1.570796327 0 0.4"/>
  </joint>
  <joint name="RR_hip_joint" type="revolute">
    <parent link="body"/>
    <child link="RR_hip"/>
    <origin xyz="-0.2 -0.06 0" rpy="-1.570796327 -0.3 1.570796327"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.8" upper="0.8" effort="12" velocity="30"/>
  </joint>
  <joint name="RR_thigh_joint" type="revolute">
    <parent link="RR_hip"/>
    <child link="RR_thigh"/>
    <origin xyz="-0.06687355424 -0.02068641447 0" rpy="-1.570796327 0.8707963268 1.870796327"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592654" upper="3.141592654" effort="12" velocity="30"/>
  </joint>
  <joint name="RR_calf_joint" type="revolute">
    <parent link="RR_thigh"/>
    <child link="RR_calf"/>
    <origin xyz="0.1288435374 -0.1529684375 0" rpy="0 0 0.3"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592654" upper="3.141592654" effort="12" velocity="30"/>
  </joint>
  <joint name="RR_foot_fixed" type="fixed">
    <parent link="RR_calf"/>
    <child link="RR_foot"/>
    <origin xyz="0.07788366846 -0.1842121988 0" rpy="-1.570796327 0 0.4"/>
  </joint>
</robot>
