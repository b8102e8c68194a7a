<?xml version="1.0"?>
<!-- Test tree for the dynamics tests: a hexapod, branched differently from the quadruped (six legs of three
     moving links: coxa axis z, femur and tibia axes y, legs placed around a hexagon by rotated joint origins).
     Leg 2 carries a massive fixed "leg2_housing" between femur and tibia (merged into the femur; the tibia is
     re-attached through it), the torso a fixed "payload", leg 5 a foot with mass; tip frames leg<k>_foot.
     Per-leg masses, offsets and off-diagonal inertias vary so that no two legs are alike.
     Expected: N_B = 19, n = 24, depth 4. Generated once by a throwaway script; edit by hand. -->
<robot name="hexapod">
  <link name="torso">
    <inertial>
      <origin xyz="0.01 -0.005 0.02" rpy="0.05 -0.04 0.1"/>
      <mass value="6"/>
      <inertia ixx="0.09" ixy="0.004" ixz="-0.003" iyy="0.11" iyz="0.002" izz="0.17"/>
    </inertial>
    <collision>
      <geometry><cylinder radius="0.22" length="0.08"/></geometry>
    </collision>
  </link>
  <joint name="payload_mount" type="fixed">
    <parent link="torso"/>
    <child link="payload"/>
    <origin xyz="-0.05 0.03 0.07" rpy="0.1 0.2 -0.3"/>
  </joint>
  <link name="payload">
    <inertial>
      <origin xyz="0.02 0 0.01" rpy="0 0.3 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.004" ixy="0.0005" ixz="-0.0004" iyy="0.006" iyz="0.0003" izz="0.005"/>
    </inertial>
  </link>

  <!-- leg 1 at 30 deg -->
  <joint name="leg1_coxa_joint" type="revolute">
    <parent link="torso"/>
    <child link="leg1_coxa"/>
    <origin xyz="0.216506 0.125 -0.01" rpy="0.02 -0.01 0.523599"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.8" upper="0.8" effort="40" velocity="8"/>
  </joint>
  <link name="leg1_coxa">
    <inertial>
      <origin xyz="0.025 0.002 0" rpy="0.1 0 0.05"/>
      <mass value="0.32"/>
      <inertia ixx="0.00016" ixy="0.00002" ixz="-0.00001" iyy="0.0003" iyz="0.000015" izz="0.00032"/>
    </inertial>
  </link>
  <joint name="leg1_femur_joint" type="revolute">
    <parent link="leg1_coxa"/>
    <child link="leg1_femur"/>
    <origin xyz="0.05 0 0" rpy="0.05 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="60" velocity="8"/>
  </joint>
  <link name="leg1_femur">
    <inertial>
      <origin xyz="0.06 -0.003 0.004" rpy="0 -0.05 0.1"/>
      <mass value="0.53"/>
      <inertia ixx="0.0002" ixy="-0.00003" ixz="0.00002" iyy="0.00111" iyz="-0.00001" izz="0.00115"/>
    </inertial>
    <collision>
      <origin xyz="0.06 0 0" rpy="0 1.5707963 0"/>
      <geometry><cylinder radius="0.015" length="0.12"/></geometry>
    </collision>
  </link>
  <joint name="leg1_tibia_joint" type="revolute">
    <parent link="leg1_femur"/>
    <child link="leg1_tibia"/>
    <origin xyz="0.12 0 0" rpy="0 0.3 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="60" velocity="8"/>
  </joint>
  <link name="leg1_tibia">
    <inertial>
      <origin xyz="0.05 0.001 -0.03" rpy="0.02 0.1 -0.03"/>
      <mass value="0.26"/>
      <inertia ixx="0.0004" ixy="0.00004" ixz="0.00006" iyy="0.00061" iyz="-0.00002" izz="0.00028"/>
    </inertial>
  </link>
  <joint name="leg1_foot_mount" type="fixed">
    <parent link="leg1_tibia"/>
    <child link="leg1_foot"/>
    <origin xyz="0.1 0 -0.08" rpy="0 0.1 0"/>
  </joint>
  <link name="leg1_foot">
    <collision>
      <geometry><sphere radius="0.012"/></geometry>
    </collision>
  </link>

  <!-- leg 2 at 90 deg -->
  <joint name="leg2_coxa_joint" type="revolute">
    <parent link="torso"/>
    <child link="leg2_coxa"/>
    <origin xyz="0 0.25 0" rpy="0.04 -0.02 1.570796"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.8" upper="0.8" effort="40" velocity="8"/>
  </joint>
  <link name="leg2_coxa">
    <inertial>
      <origin xyz="0.025 0.004 0" rpy="0.2 0 0.05"/>
      <mass value="0.34"/>
      <inertia ixx="0.00017" ixy="0.00002" ixz="-0.00001" iyy="0.0003" iyz="0.000015" izz="0.00032"/>
    </inertial>
  </link>
  <joint name="leg2_femur_joint" type="revolute">
    <parent link="leg2_coxa"/>
    <child link="leg2_femur"/>
    <origin xyz="0.05 0 0" rpy="0.1 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="60" velocity="8"/>
  </joint>
  <link name="leg2_femur">
    <inertial>
      <origin xyz="0.06 -0.006 0.004" rpy="0 -0.1 0.1"/>
      <mass value="0.56"/>
      <inertia ixx="0.0002" ixy="-0.00003" ixz="0.00002" iyy="0.00112" iyz="-0.00001" izz="0.00115"/>
    </inertial>
    <collision>
      <origin xyz="0.06 0 0" rpy="0 1.5707963 0"/>
      <geometry><cylinder radius="0.015" length="0.12"/></geometry>
    </collision>
  </link>
  <joint name="leg2_housing_mount" type="fixed">
    <parent link="leg2_femur"/>
    <child link="leg2_housing"/>
    <origin xyz="0.1 0.01 -0.005" rpy="0.2 -0.1 0.3"/>
  </joint>
  <link name="leg2_housing">
    <inertial>
      <origin xyz="0.01 0.005 -0.004" rpy="0.3 0.2 -0.1"/>
      <mass value="0.25"/>
      <inertia ixx="0.00012" ixy="0.00001" ixz="-0.000012" iyy="0.00009" iyz="0.000008" izz="0.0001"/>
    </inertial>
  </link>
  <joint name="leg2_tibia_joint" type="revolute">
    <parent link="leg2_housing"/>
    <child link="leg2_tibia"/>
    <origin xyz="0.02 -0.005 0.003" rpy="-0.2 0.35 -0.25"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="60" velocity="8"/>
  </joint>
  <link name="leg2_tibia">
    <inertial>
      <origin xyz="0.05 0.002 -0.03" rpy="0.04 0.1 -0.06"/>
      <mass value="0.27"/>
      <inertia ixx="0.0004" ixy="0.00004" ixz="0.00006" iyy="0.00062" iyz="-0.00002" izz="0.00028"/>
    </inertial>
  </link>
  <joint name="leg2_foot_mount" type="fixed">
    <parent link="leg2_tibia"/>
    <child link="leg2_foot"/>
    <origin xyz="0.1 0 -0.08" rpy="0 0.2 0"/>
  </joint>
  <link name="leg2_foot">
    <collision>
      <geometry><sphere radius="0.012"/></geometry>
    </collision>
  </link>

  <!-- leg 3 at 150 deg -->
  <joint name="leg3_coxa_joint" type="revolute">
    <parent link="torso"/>
    <child link="leg3_coxa"/>
    <origin xyz="-0.216506 0.125 -0.01" rpy="0.06 -0.03 2.617994"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.8" upper="0.8" effort="40" velocity="8"/>
  </joint>
  <link name="leg3_coxa">
    <inertial>
      <origin xyz="0.025 0.006 0" rpy="0.3 0 0.05"/>
      <mass value="0.36"/>
      <inertia ixx="0.00018" ixy="0.00002" ixz="-0.00001" iyy="0.0003" iyz="0.000015" izz="0.00032"/>
    </inertial>
  </link>
  <joint name="leg3_femur_joint" type="revolute">
    <parent link="leg3_coxa"/>
    <child link="leg3_femur"/>
    <origin xyz="0.05 0 0" rpy="0.15 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="60" velocity="8"/>
  </joint>
  <link name="leg3_femur">
    <inertial>
      <origin xyz="0.06 -0.009 0.004" rpy="0 -0.15 0.1"/>
      <mass value="0.59"/>
      <inertia ixx="0.0002" ixy="-0.00003" ixz="0.00002" iyy="0.00113" iyz="-0.00001" izz="0.00115"/>
    </inertial>
    <collision>
      <origin xyz="0.06 0 0" rpy="0 1.5707963 0"/>
      <geometry><cylinder radius="0.015" length="0.12"/></geometry>
    </collision>
  </link>
  <joint name="leg3_tibia_joint" type="revolute">
    <parent link="leg3_femur"/>
    <child link="leg3_tibia"/>
    <origin xyz="0.12 0 0" rpy="0 0.3 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="60" velocity="8"/>
  </joint>
  <link name="leg3_tibia">
    <inertial>
      <origin xyz="0.05 0.003 -0.03" rpy="0.06 0.1 -0.09"/>
      <mass value="0.28"/>
      <inertia ixx="0.0004" ixy="0.00004" ixz="0.00006" iyy="0.00063" iyz="-0.00002" izz="0.00028"/>
    </inertial>
  </link>
  <joint name="leg3_foot_mount" type="fixed">
    <parent link="leg3_tibia"/>
    <child link="leg3_foot"/>
    <origin xyz="0.1 0 -0.08" rpy="0 0.3 0"/>
  </joint>
  <link name="leg3_foot">
    <collision>
      <geometry><sphere radius="0.012"/></geometry>
    </collision>
  </link>

  <!-- leg 4 at 210 deg -->
  <joint name="leg4_coxa_joint" type="revolute">
    <parent link="torso"/>
    <child link="leg4_coxa"/>
    <origin xyz="-0.216506 -0.125 0" rpy="0.08 -0.04 3.665191"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.8" upper="0.8" effort="40" velocity="8"/>
  </joint>
  <link name="leg4_coxa">
    <inertial>
      <origin xyz="0.025 0.008 0" rpy="0.4 0 0.05"/>
      <mass value="0.38"/>
      <inertia ixx="0.00019" ixy="0.00002" ixz="-0.00001" iyy="0.0003" iyz="0.000015" izz="0.00032"/>
    </inertial>
  </link>
  <joint name="leg4_femur_joint" type="revolute">
    <parent link="leg4_coxa"/>
    <child link="leg4_femur"/>
    <origin xyz="0.05 0 0" rpy="0.2 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="60" velocity="8"/>
  </joint>
  <link name="leg4_femur">
    <inertial>
      <origin xyz="0.06 -0.012 0.004" rpy="0 -0.2 0.1"/>
      <mass value="0.62"/>
      <inertia ixx="0.0002" ixy="-0.00003" ixz="0.00002" iyy="0.00114" iyz="-0.00001" izz="0.00115"/>
    </inertial>
    <collision>
      <origin xyz="0.06 0 0" rpy="0 1.5707963 0"/>
      <geometry><cylinder radius="0.015" length="0.12"/></geometry>
    </collision>
  </link>
  <joint name="leg4_tibia_joint" type="revolute">
    <parent link="leg4_femur"/>
    <child link="leg4_tibia"/>
    <origin xyz="0.12 0 0" rpy="0 0.3 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="60" velocity="8"/>
  </joint>
  <link name="leg4_tibia">
    <inertial>
      <origin xyz="0.05 0.004 -0.03" rpy="0.08 0.1 -0.12"/>
      <mass value="0.29"/>
      <inertia ixx="0.0004" ixy="0.00004" ixz="0.00006" iyy="0.00064" iyz="-0.00002" izz="0.00028"/>
    </inertial>
  </link>
  <joint name="leg4_foot_mount" type="fixed">
    <parent link="leg4_tibia"/>
    <child link="leg4_foot"/>
    <origin xyz="0.1 0 -0.08" rpy="0 0.4 0"/>
  </joint>
  <link name="leg4_foot">
    <collision>
      <geometry><sphere radius="0.012"/></geometry>
    </collision>
  </link>

  <!-- leg 5 at 270 deg -->
  <joint name="leg5_coxa_joint" type="revolute">
    <parent link="torso"/>
    <child link="leg5_coxa"/>
    <origin xyz="0 -0.25 -0.01" rpy="0.1 -0.05 4.712389"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.8" upper="0.8" effort="40" velocity="8"/>
  </joint>
  <link name="leg5_coxa">
    <inertial>
      <origin xyz="0.025 0.01 0" rpy="0.5 0 0.05"/>
      <mass value="0.4"/>
      <inertia ixx="0.0002" ixy="0.00002" ixz="-0.00001" iyy="0.0003" iyz="0.000015" izz="0.00032"/>
    </inertial>
  </link>
  <joint name="leg5_femur_joint" type="revolute">
    <parent link="leg5_coxa"/>
    <child link="leg5_femur"/>
    <origin xyz="0.05 0 0" rpy="0.25 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="60" velocity="8"/>
  </joint>
  <link name="leg5_femur">
    <inertial>
      <origin xyz="0.06 -0.015 0.004" rpy="0 -0.25 0.1"/>
      <mass value="0.65"/>
      <inertia ixx="0.0002" ixy="-0.00003" ixz="0.00002" iyy="0.00115" iyz="-0.00001" izz="0.00115"/>
    </inertial>
    <collision>
      <origin xyz="0.06 0 0" rpy="0 1.5707963 0"/>
      <geometry><cylinder radius="0.015" length="0.12"/></geometry>
    </collision>
  </link>
  <joint name="leg5_tibia_joint" type="revolute">
    <parent link="leg5_femur"/>
    <child link="leg5_tibia"/>
    <origin xyz="0.12 0 0" rpy="0 0.3 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="60" velocity="8"/>
  </joint>
  <link name="leg5_tibia">
    <inertial>
      <origin xyz="0.05 0.005 -0.03" rpy="0.1 0.1 -0.15"/>
      <mass value="0.3"/>
      <inertia ixx="0.0004" ixy="0.00004" ixz="0.00006" iyy="0.00065" iyz="-0.00002" izz="0.00028"/>
    </inertial>
  </link>
  <joint name="leg5_foot_mount" type="fixed">
    <parent link="leg5_tibia"/>
    <child link="leg5_foot"/>
    <origin xyz="0.1 0 -0.08" rpy="0 0.5 0"/>
  </joint>
  <link name="leg5_foot">
    <inertial>
      <origin xyz="0 0 -0.005" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="0.000002" ixy="0" ixz="0" iyy="0.000002" iyz="0" izz="0.000002"/>
    </inertial>
    <collision>
      <geometry><sphere radius="0.012"/></geometry>
    </collision>
  </link>

  <!-- leg 6 at 330 deg -->
  <joint name="leg6_coxa_joint" type="revolute">
    <parent link="torso"/>
    <child link="leg6_coxa"/>
    <origin xyz="0.216506 -0.125 0" rpy="0.12 -0.06 5.759587"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.8" upper="0.8" effort="40" velocity="8"/>
  </joint>
  <link name="leg6_coxa">
    <inertial>
      <origin xyz="0.025 0.012 0" rpy="0.6 0 0.05"/>
      <mass value="0.42"/>
      <inertia ixx="0.00021" ixy="0.00002" ixz="-0.00001" iyy="0.0003" iyz="0.000015" izz="0.00032"/>
    </inertial>
  </link>
  <joint name="leg6_femur_joint" type="revolute">
    <parent link="leg6_coxa"/>
    <child link="leg6_femur"/>
    <origin xyz="0.05 0 0" rpy="0.3 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="60" velocity="8"/>
  </joint>
  <link name="leg6_femur">
    <inertial>
      <origin xyz="0.06 -0.018 0.004" rpy="0 -0.3 0.1"/>
      <mass value="0.68"/>
      <inertia ixx="0.0002" ixy="-0.00003" ixz="0.00002" iyy="0.00116" iyz="-0.00001" izz="0.00115"/>
    </inertial>
    <collision>
      <origin xyz="0.06 0 0" rpy="0 1.5707963 0"/>
      <geometry><cylinder radius="0.015" length="0.12"/></geometry>
    </collision>
  </link>
  <joint name="leg6_tibia_joint" type="revolute">
    <parent link="leg6_femur"/>
    <child link="leg6_tibia"/>
    <origin xyz="0.12 0 0" rpy="0 0.3 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="60" velocity="8"/>
  </joint>
  <link name="leg6_tibia">
    <inertial>
      <origin xyz="0.05 0.006 -0.03" rpy="0.12 0.1 -0.18"/>
      <mass value="0.31"/>
      <inertia ixx="0.0004" ixy="0.00004" ixz="0.00006" iyy="0.00066" iyz="-0.00002" izz="0.00028"/>
    </inertial>
  </link>
  <joint name="leg6_foot_mount" type="fixed">
    <parent link="leg6_tibia"/>
    <child link="leg6_foot"/>
    <origin xyz="0.1 0 -0.08" rpy="0 0.6 0"/>
  </joint>
  <link name="leg6_foot">
    <collision>
      <geometry><sphere radius="0.012"/></geometry>
    </collision>
  </link>
</robot>
