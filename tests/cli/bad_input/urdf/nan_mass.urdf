<?xml version="1.0"?>
<!-- Bad-input corpus (bad_input_corpus_test.cpp): models/quadruped.urdf with one fault -->
<!-- The dog-sized quadruped of Wensing, Palmer & Orin (2015), Sec. 5: 76 kg, hip height 0.60 m, torso 1.2 m x 0.35 m.
     Every number and its reasoning: models/README.md. Joint signs (all legs alike):
       <leg>_abad  axis +x: q > 0 swings the foot toward +y (left)
       <leg>_hip   axis +y: q > 0 swings the thigh backward (foot toward -x)
       <leg>_knee  axis -y: q > 0 is flexion; the knee points backward (shank turns forward relative to the thigh)
     At q = 0 the leg hangs straight down under its ab/ad axis. Standing pose: models/quadruped.yaml. -->
<robot name="quadruped">
  <link name="torso">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="nan"/>
      <inertia ixx="0.6766666667" ixy="0" ixz="0" iyy="6.825" iyz="0" izz="7.2916666667"/>
    </inertial>
    <collision name="torso_box">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="1.2 0.35 0.15"/></geometry>
    </collision>
  </link>

  <!-- leg lf -->
  <joint name="lf_abad" type="revolute">
    <parent link="torso"/>
    <child link="lf_hip_link"/>
    <origin xyz="0.5 0.225 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.5" upper="0.5" effort="200" velocity="15"/>
  </joint>
  <link name="lf_hip_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.0010125" ixy="0" ixz="0" iyy="0.0013395833" iyz="0" izz="0.0013395833"/>
    </inertial>
    <collision name="lf_hip_cylinder">
      <origin xyz="0 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.045" length="0.1"/></geometry>
    </collision>
  </link>
  <joint name="lf_hip" type="revolute">
    <parent link="lf_hip_link"/>
    <child link="lf_thigh_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.2" upper="2.2" effort="350" velocity="20"/>
  </joint>
  <link name="lf_thigh_link">
    <inertial>
      <origin xyz="0 0 -0.16" rpy="0 0 0"/>
      <mass value="3"/>
      <inertia ixx="0.026275" ixy="0" ixz="0" iyy="0.026275" iyz="0" izz="0.00135"/>
    </inertial>
    <collision name="lf_thigh_cylinder">
      <origin xyz="0 0 -0.16" rpy="0 0 0"/>
      <geometry><cylinder radius="0.03" length="0.32"/></geometry>
    </collision>
  </link>
  <joint name="lf_knee" type="revolute">
    <parent link="lf_thigh_link"/>
    <child link="lf_shank_link"/>
    <origin xyz="0 0 -0.32" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0.15" upper="2.3" effort="400" velocity="25"/>
  </joint>
  <link name="lf_shank_link">
    <inertial>
      <origin xyz="0 0 -0.16" rpy="0 0 0"/>
      <mass value="0.9"/>
      <inertia ixx="0.00777" ixy="0" ixz="0" iyy="0.00777" iyz="0" izz="0.00018"/>
    </inertial>
    <collision name="lf_shank_cylinder">
      <origin xyz="0 0 -0.16" rpy="0 0 0"/>
      <geometry><cylinder radius="0.02" length="0.32"/></geometry>
    </collision>
  </link>
  <joint name="lf_foot_fixed" type="fixed">
    <parent link="lf_shank_link"/>
    <child link="lf_foot"/>
    <origin xyz="0 0 -0.32" rpy="0 0 0"/>
  </joint>
  <link name="lf_foot">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="0.000025" ixy="0" ixz="0" iyy="0.000025" iyz="0" izz="0.000025"/>
    </inertial>
    <collision name="lf_foot_sphere">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.025"/></geometry>
    </collision>
  </link>

  <!-- leg rf -->
  <joint name="rf_abad" type="revolute">
    <parent link="torso"/>
    <child link="rf_hip_link"/>
    <origin xyz="0.5 -0.225 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.5" upper="0.5" effort="200" velocity="15"/>
  </joint>
  <link name="rf_hip_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.0010125" ixy="0" ixz="0" iyy="0.0013395833" iyz="0" izz="0.0013395833"/>
    </inertial>
    <collision name="rf_hip_cylinder">
      <origin xyz="0 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.045" length="0.1"/></geometry>
    </collision>
  </link>
  <joint name="rf_hip" type="revolute">
    <parent link="rf_hip_link"/>
    <child link="rf_thigh_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.2" upper="2.2" effort="350" velocity="20"/>
  </joint>
  <link name="rf_thigh_link">
    <inertial>
      <origin xyz="0 0 -0.16" rpy="0 0 0"/>
      <mass value="3"/>
      <inertia ixx="0.026275" ixy="0" ixz="0" iyy="0.026275" iyz="0" izz="0.00135"/>
    </inertial>
    <collision name="rf_thigh_cylinder">
      <origin xyz="0 0 -0.16" rpy="0 0 0"/>
      <geometry><cylinder radius="0.03" length="0.32"/></geometry>
    </collision>
  </link>
  <joint name="rf_knee" type="revolute">
    <parent link="rf_thigh_link"/>
    <child link="rf_shank_link"/>
    <origin xyz="0 0 -0.32" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0.15" upper="2.3" effort="400" velocity="25"/>
  </joint>
  <link name="rf_shank_link">
    <inertial>
      <origin xyz="0 0 -0.16" rpy="0 0 0"/>
      <mass value="0.9"/>
      <inertia ixx="0.00777" ixy="0" ixz="0" iyy="0.00777" iyz="0" izz="0.00018"/>
    </inertial>
    <collision name="rf_shank_cylinder">
      <origin xyz="0 0 -0.16" rpy="0 0 0"/>
      <geometry><cylinder radius="0.02" length="0.32"/></geometry>
    </collision>
  </link>
  <joint name="rf_foot_fixed" type="fixed">
    <parent link="rf_shank_link"/>
    <child link="rf_foot"/>
    <origin xyz="0 0 -0.32" rpy="0 0 0"/>
  </joint>
  <link name="rf_foot">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="0.000025" ixy="0" ixz="0" iyy="0.000025" iyz="0" izz="0.000025"/>
    </inertial>
    <collision name="rf_foot_sphere">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.025"/></geometry>
    </collision>
  </link>

  <!-- leg lh -->
  <joint name="lh_abad" type="revolute">
    <parent link="torso"/>
    <child link="lh_hip_link"/>
    <origin xyz="-0.5 0.225 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.5" upper="0.5" effort="200" velocity="15"/>
  </joint>
  <link name="lh_hip_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.0010125" ixy="0" ixz="0" iyy="0.0013395833" iyz="0" izz="0.0013395833"/>
    </inertial>
    <collision name="lh_hip_cylinder">
      <origin xyz="0 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.045" length="0.1"/></geometry>
    </collision>
  </link>
  <joint name="lh_hip" type="revolute">
    <parent link="lh_hip_link"/>
    <child link="lh_thigh_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.2" upper="2.2" effort="350" velocity="20"/>
  </joint>
  <link name="lh_thigh_link">
    <inertial>
      <origin xyz="0 0 -0.16" rpy="0 0 0"/>
      <mass value="3"/>
      <inertia ixx="0.026275" ixy="0" ixz="0" iyy="0.026275" iyz="0" izz="0.00135"/>
    </inertial>
    <collision name="lh_thigh_cylinder">
      <origin xyz="0 0 -0.16" rpy="0 0 0"/>
      <geometry><cylinder radius="0.03" length="0.32"/></geometry>
    </collision>
  </link>
  <joint name="lh_knee" type="revolute">
    <parent link="lh_thigh_link"/>
    <child link="lh_shank_link"/>
    <origin xyz="0 0 -0.32" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0.15" upper="2.3" effort="400" velocity="25"/>
  </joint>
  <link name="lh_shank_link">
    <inertial>
      <origin xyz="0 0 -0.16" rpy="0 0 0"/>
      <mass value="0.9"/>
      <inertia ixx="0.00777" ixy="0" ixz="0" iyy="0.00777" iyz="0" izz="0.00018"/>
    </inertial>
    <collision name="lh_shank_cylinder">
      <origin xyz="0 0 -0.16" rpy="0 0 0"/>
      <geometry><cylinder radius="0.02" length="0.32"/></geometry>
    </collision>
  </link>
  <joint name="lh_foot_fixed" type="fixed">
    <parent link="lh_shank_link"/>
    <child link="lh_foot"/>
    <origin xyz="0 0 -0.32" rpy="0 0 0"/>
  </joint>
  <link name="lh_foot">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="0.000025" ixy="0" ixz="0" iyy="0.000025" iyz="0" izz="0.000025"/>
    </inertial>
    <collision name="lh_foot_sphere">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.025"/></geometry>
    </collision>
  </link>

  <!-- leg rh -->
  <joint name="rh_abad" type="revolute">
    <parent link="torso"/>
    <child link="rh_hip_link"/>
    <origin xyz="-0.5 -0.225 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.5" upper="0.5" effort="200" velocity="15"/>
  </joint>
  <link name="rh_hip_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.0010125" ixy="0" ixz="0" iyy="0.0013395833" iyz="0" izz="0.0013395833"/>
    </inertial>
    <collision name="rh_hip_cylinder">
      <origin xyz="0 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.045" length="0.1"/></geometry>
    </collision>
  </link>
  <joint name="rh_hip" type="revolute">
    <parent link="rh_hip_link"/>
    <child link="rh_thigh_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.2" upper="2.2" effort="350" velocity="20"/>
  </joint>
  <link name="rh_thigh_link">
    <inertial>
      <origin xyz="0 0 -0.16" rpy="0 0 0"/>
      <mass value="3"/>
      <inertia ixx="0.026275" ixy="0" ixz="0" iyy="0.026275" iyz="0" izz="0.00135"/>
    </inertial>
    <collision name="rh_thigh_cylinder">
      <origin xyz="0 0 -0.16" rpy="0 0 0"/>
      <geometry><cylinder radius="0.03" length="0.32"/></geometry>
    </collision>
  </link>
  <joint name="rh_knee" type="revolute">
    <parent link="rh_thigh_link"/>
    <child link="rh_shank_link"/>
    <origin xyz="0 0 -0.32" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0.15" upper="2.3" effort="400" velocity="25"/>
  </joint>
  <link name="rh_shank_link">
    <inertial>
      <origin xyz="0 0 -0.16" rpy="0 0 0"/>
      <mass value="0.9"/>
      <inertia ixx="0.00777" ixy="0" ixz="0" iyy="0.00777" iyz="0" izz="0.00018"/>
    </inertial>
    <collision name="rh_shank_cylinder">
      <origin xyz="0 0 -0.16" rpy="0 0 0"/>
      <geometry><cylinder radius="0.02" length="0.32"/></geometry>
    </collision>
  </link>
  <joint name="rh_foot_fixed" type="fixed">
    <parent link="rh_shank_link"/>
    <child link="rh_foot"/>
    <origin xyz="0 0 -0.32" rpy="0 0 0"/>
  </joint>
  <link name="rh_foot">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="0.000025" ixy="0" ixz="0" iyy="0.000025" iyz="0" izz="0.000025"/>
    </inertial>
    <collision name="rh_foot_sphere">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.025"/></geometry>
    </collision>
  </link>
</robot>
