<?xml version="1.0"?>
<!-- Test robot of our own (models/README.md, "Test robots"), generated once; edit by hand and keep the README in step. -->
<robot name="tiny_mesh">
  <link name="chassis">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.0015625" ixy="0" ixz="0" iyy="0.0063625" iyz="0" izz="0.0073"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="package://tiny_quad_description/meshes/chassis.stl"/></geometry>
    </collision>
  </link>
  <link name="front_left_shoulder">
    <inertial>
      <origin xyz="0 0.015 0" rpy="0 0 0"/>
      <mass value="0.08"/>
      <inertia ixx="4.716666667e-05" ixy="0" ixz="0" iyy="9e-06" iyz="0" izz="4.716666667e-05"/>
    </inertial>
    <collision>
      <origin xyz="0 0.03 0" rpy="0 0 0"/>
      <geometry><mesh filename="package://tiny_quad_description/meshes/hip.stl"/></geometry>
    </collision>
  </link>
  <link name="front_left_upper_leg">
    <inertial>
      <origin xyz="0.004 0.003 -0.04" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="9.895833333e-05" ixy="0" ixz="1e-05" iyy="9.895833333e-05" iyz="0" izz="3.125e-05"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="package://tiny_quad_description/meshes/upper_leg.stl"/></geometry>
    </collision>
  </link>
  <link name="front_left_lower_leg">
    <inertial>
      <origin xyz="0 0 -0.06" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="4.447916667e-05" ixy="0" ixz="0" iyy="4.447916667e-05" iyz="0" izz="5.625e-06"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="package://tiny_quad_description/meshes/lower_leg.stl"/></geometry>
    </collision>
  </link>
  <link name="front_left_foot">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="8e-07" ixy="0" ixz="0" iyy="8e-07" iyz="0" izz="8e-07"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="package://tiny_quad_description/meshes/foot.stl"/></geometry>
    </collision>
  </link>
  <link name="front_right_shoulder">
    <inertial>
      <origin xyz="0 -0.015 0" rpy="0 0 0"/>
      <mass value="0.08"/>
      <inertia ixx="4.716666667e-05" ixy="0" ixz="0" iyy="9e-06" iyz="0" izz="4.716666667e-05"/>
    </inertial>
    <collision>
      <origin xyz="0 -0.03 0" rpy="0 0 0"/>
      <geometry><mesh filename="package://tiny_quad_description/meshes/hip.stl"/></geometry>
    </collision>
  </link>
  <link name="front_right_upper_leg">
    <inertial>
      <origin xyz="0.004 -0.003 -0.04" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="9.895833333e-05" ixy="0" ixz="1e-05" iyy="9.895833333e-05" iyz="0" izz="3.125e-05"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="package://tiny_quad_description/meshes/upper_leg.stl"/></geometry>
    </collision>
  </link>
  <link name="front_right_lower_leg">
    <inertial>
      <origin xyz="0 0 -0.06" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="4.447916667e-05" ixy="0" ixz="0" iyy="4.447916667e-05" iyz="0" izz="5.625e-06"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="package://tiny_quad_description/meshes/lower_leg.stl"/></geometry>
    </collision>
  </link>
  <link name="front_right_foot">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="8e-07" ixy="0" ixz="0" iyy="8e-07" iyz="0" izz="8e-07"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="package://tiny_quad_description/meshes/foot.stl"/></geometry>
    </collision>
  </link>
  <link name="rear_left_shoulder">
    <inertial>
      <origin xyz="0 0.015 0" rpy="0 0 0"/>
      <mass value="0.08"/>
      <inertia ixx="4.716666667e-05" ixy="0" ixz="0" iyy="9e-06" iyz="0" izz="4.716666667e-05"/>
    </inertial>
    <collision>
      <origin xyz="0 0.03 0" rpy="0 0 0"/>
      <geometry><mesh filename="package://tiny_quad_description/meshes/hip.stl"/></geometry>
    </collision>
  </link>
  <link name="rear_left_upper_leg">
    <inertial>
      <origin xyz="-0.004 0.003 -0.04" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="9.895833333e-05" ixy="0" ixz="-1e-05" iyy="9.895833333e-05" iyz="0" izz="3.125e-05"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="package://tiny_quad_description/meshes/upper_leg.stl"/></geometry>
    </collision>
  </link>
  <link name="rear_left_lower_leg">
    <inertial>
      <origin xyz="0 0 -0.06" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="4.447916667e-05" ixy="0" ixz="0" iyy="4.447916667e-05" iyz="0" izz="5.625e-06"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="package://tiny_quad_description/meshes/lower_leg.stl"/></geometry>
    </collision>
  </link>
  <link name="rear_left_foot">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="8e-07" ixy="0" ixz="0" iyy="8e-07" iyz="0" izz="8e-07"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="package://tiny_quad_description/meshes/foot.stl"/></geometry>
    </collision>
  </link>
  <link name="rear_right_shoulder">
    <inertial>
      <origin xyz="0 -0.015 0" rpy="0 0 0"/>
      <mass value="0.08"/>
      <inertia ixx="4.716666667e-05" ixy="0" ixz="0" iyy="9e-06" iyz="0" izz="4.716666667e-05"/>
    </inertial>
    <collision>
      <origin xyz="0 -0.03 0" rpy="0 0 0"/>
      <geometry><mesh filename="package://tiny_quad_description/meshes/hip.stl"/></geometry>
    </collision>
  </link>
  <link name="rear_right_upper_leg">
    <inertial>
      <origin xyz="-0.004 -0.003 -0.04" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="9.895833333e-05" ixy="0" ixz="-1e-05" iyy="9.895833333e-05" iyz="0" izz="3.125e-05"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="package://tiny_quad_description/meshes/upper_leg.stl"/></geometry>
    </collision>
  </link>
  <link name="rear_right_lower_leg">
    <inertial>
      <origin xyz="0 0 -0.06" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="4.447916667e-05" ixy="0" ixz="0" iyy="4.447916667e-05" iyz="0" izz="5.625e-06"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="package://tiny_quad_description/meshes/lower_leg.stl"/></geometry>
    </collision>
  </link>
  <link name="rear_right_foot">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="8e-07" ixy="0" ixz="0" iyy="8e-07" iyz="0" izz="8e-07"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="package://tiny_quad_description/meshes/foot.stl"/></geometry>
    </collision>
  </link>
  <joint name="front_left_abad" type="revolute">
    <parent link="chassis"/>
    <child link="front_left_shoulder"/>
    <origin xyz="0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-10" upper="10" effort="1000" velocity="1000"/>
  </joint>
  <joint name="front_left_hip" type="revolute">
    <parent link="front_left_shoulder"/>
    <child link="front_left_upper_leg"/>
    <origin xyz="0 0.03 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-10" upper="10" effort="1000" velocity="1000"/>
  </joint>
  <joint name="front_left_knee" type="revolute">
    <parent link="front_left_upper_leg"/>
    <child link="front_left_lower_leg"/>
    <origin xyz="0 0 -0.1" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-10" upper="10" effort="1000" velocity="1000"/>
  </joint>
  <joint name="front_left_ankle_fixed" type="fixed">
    <parent link="front_left_lower_leg"/>
    <child link="front_left_foot"/>
    <origin xyz="0 0 -0.1" rpy="0 0 0"/>
  </joint>
  <joint name="front_right_abad" type="revolute">
    <parent link="chassis"/>
    <child link="front_right_shoulder"/>
    <origin xyz="0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-10" upper="10" effort="1000" velocity="1000"/>
  </joint>
  <joint name="front_right_hip" type="revolute">
    <parent link="front_right_shoulder"/>
    <child link="front_right_upper_leg"/>
    <origin xyz="0 -0.03 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-10" upper="10" effort="1000" velocity="1000"/>
  </joint>
  <joint name="front_right_knee" type="revolute">
    <parent link="front_right_upper_leg"/>
    <child link="front_right_lower_leg"/>
    <origin xyz="0 0 -0.1" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-10" upper="10" effort="1000" velocity="1000"/>
  </joint>
  <joint name="front_right_ankle_fixed" type="fixed">
    <parent link="front_right_lower_leg"/>
    <child link="front_right_foot"/>
    <origin xyz="0 0 -0.1" rpy="0 0 0"/>
  </joint>
  <joint name="rear_left_abad" type="revolute">
    <parent link="chassis"/>
    <child link="rear_left_shoulder"/>
    <origin xyz="-0.1 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-10" upper="10" effort="1000" velocity="1000"/>
  </joint>
  <joint name="rear_left_hip" type="revolute">
    <parent link="rear_left_shoulder"/>
    <child link="rear_left_upper_leg"/>
    <origin xyz="0 0.03 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-10" upper="10" effort="1000" velocity="1000"/>
  </joint>
  <joint name="rear_left_knee" type="revolute">
    <parent link="rear_left_upper_leg"/>
    <child link="rear_left_lower_leg"/>
    <origin xyz="0 0 -0.1" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-10" upper="10" effort="1000" velocity="1000"/>
  </joint>
  <joint name="rear_left_ankle_fixed" type="fixed">
    <parent link="rear_left_lower_leg"/>
    <child link="rear_left_foot"/>
    <origin xyz="0 0 -0.1" rpy="0 0 0"/>
  </joint>
  <joint name="rear_right_abad" type="revolute">
    <parent link="chassis"/>
    <child link="rear_right_shoulder"/>
    <origin xyz="-0.1 -0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-10" upper="10" effort="1000" velocity="1000"/>
  </joint>
  <joint name="rear_right_hip" type="revolute">
    <parent link="rear_right_shoulder"/>
    <child link="rear_right_upper_leg"/>
    <origin xyz="0 -0.03 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-10" upper="10" effort="1000" velocity="1000"/>
  </joint>
  <joint name="rear_right_knee" type="revolute">
    <parent link="rear_right_upper_leg"/>
    <child link="rear_right_lower_leg"/>
    <origin xyz="0 0 -0.1" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-10" upper="10" effort="1000" velocity="1000"/>
  </joint>
  <joint name="rear_right_ankle_fixed" type="fixed">
    <parent link="rear_right_lower_leg"/>
    <child link="rear_right_foot"/>
    <origin xyz="0 0 -0.1" rpy="0 0 0"/>
  </joint>
</robot>
