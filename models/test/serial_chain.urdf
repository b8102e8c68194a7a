<?xml version="1.0"?>
<!-- Test tree for the dynamics tests: a floating base carrying one serial chain of seven moving links
     (six revolute/continuous joints with mixed and oblique axes, one prismatic joint), a massive fixed tool
     merged into the last link and a massless tip frame. Inertias have off-diagonal terms, COM offsets and
     rotated inertial frames; joint origins are rotated (rpy). Non-unit axes check the loader normalises them.
     Expected: N_B = 8, n = 13, depth 8, total mass 9.9 kg. Not a physical robot. -->
<robot name="serial_chain">
  <link name="base">
    <inertial>
      <origin xyz="0.02 -0.01 0.03" rpy="0.1 -0.2 0.3"/>
      <mass value="4.0"/>
      <inertia ixx="0.06" ixy="0.004" ixz="-0.002" iyy="0.05" iyz="0.003" izz="0.04"/>
    </inertial>
    <collision>
      <geometry><box size="0.3 0.2 0.1"/></geometry>
    </collision>
  </link>

  <joint name="j1" type="revolute">
    <parent link="base"/>
    <child link="link1"/>
    <origin xyz="0.1 0.05 0.2" rpy="0.3 0 0.5"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.5" upper="2.5" effort="80" velocity="6"/>
  </joint>
  <link name="link1">
    <inertial>
      <origin xyz="0.05 0.01 -0.02" rpy="0.2 0.1 -0.3"/>
      <mass value="1.5"/>
      <inertia ixx="0.012" ixy="0.001" ixz="-0.0015" iyy="0.010" iyz="0.0008" izz="0.008"/>
    </inertial>
  </link>

  <joint name="j2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0.2 0 0" rpy="0 0.4 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0" upper="2.0" effort="60" velocity="6"/>
  </joint>
  <link name="link2">
    <inertial>
      <origin xyz="0.1 -0.02 0.01" rpy="-0.4 0.3 0.2"/>
      <mass value="1.2"/>
      <inertia ixx="0.004" ixy="-0.0006" ixz="0.0004" iyy="0.011" iyz="-0.0005" izz="0.0095"/>
    </inertial>
  </link>

  <joint name="j3" type="prismatic">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0.15 0.02 -0.03" rpy="-0.2 0.1 0.7"/>
    <axis xyz="1 0.5 0"/>
    <limit lower="-0.1" upper="0.2" effort="300" velocity="1.0"/>
  </joint>
  <link name="link3">
    <inertial>
      <origin xyz="0.03 0.04 0.0" rpy="0 0.5 -0.2"/>
      <mass value="0.8"/>
      <inertia ixx="0.003" ixy="0.0004" ixz="0.0002" iyy="0.0025" iyz="-0.0003" izz="0.0035"/>
    </inertial>
  </link>

  <joint name="j4" type="revolute">
    <parent link="link3"/>
    <child link="link4"/>
    <origin xyz="0 0.1 0.05" rpy="1.2 -0.3 0.2"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.5" upper="1.5" effort="40" velocity="8"/>
  </joint>
  <link name="link4">
    <inertial>
      <origin xyz="-0.02 0.06 0.03" rpy="0.6 0 0.4"/>
      <mass value="0.7"/>
      <inertia ixx="0.0021" ixy="-0.0002" ixz="0.0003" iyy="0.0018" iyz="0.0001" izz="0.0026"/>
    </inertial>
  </link>

  <joint name="j5" type="continuous">
    <parent link="link4"/>
    <child link="link5"/>
    <origin xyz="0.05 -0.05 0.12" rpy="0 0 -0.8"/>
    <axis xyz="0 1 1"/>
    <limit effort="30" velocity="10"/>
  </joint>
  <link name="link5">
    <inertial>
      <origin xyz="0.04 0.0 0.05" rpy="0.3 -0.6 0.1"/>
      <mass value="0.6"/>
      <inertia ixx="0.0015" ixy="0.0002" ixz="-0.0001" iyy="0.0012" iyz="0.00015" izz="0.0009"/>
    </inertial>
  </link>

  <joint name="j6" type="revolute">
    <parent link="link5"/>
    <child link="link6"/>
    <origin xyz="0.08 0.03 0.06" rpy="-0.7 0.2 1.1"/>
    <axis xyz="-0.3 0.2 0.93"/>
    <limit lower="-2.0" upper="2.0" effort="20" velocity="10"/>
  </joint>
  <link name="link6">
    <inertial>
      <origin xyz="0.0 0.05 -0.03" rpy="0 0 0.9"/>
      <mass value="0.5"/>
      <inertia ixx="0.0011" ixy="-0.00015" ixz="0.0001" iyy="0.0008" iyz="-0.0001" izz="0.0012"/>
    </inertial>
  </link>

  <joint name="j7" type="revolute">
    <parent link="link6"/>
    <child link="link7"/>
    <origin xyz="0.0 0.1 0.0" rpy="0.5 0.5 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-3.0" upper="3.0" effort="10" velocity="12"/>
  </joint>
  <link name="link7">
    <inertial>
      <origin xyz="0.01 0.02 0.04" rpy="-0.2 0.3 0.4"/>
      <mass value="0.3"/>
      <inertia ixx="0.0005" ixy="0.00005" ixz="-0.00004" iyy="0.0006" iyz="0.00003" izz="0.0004"/>
    </inertial>
  </link>

  <joint name="tool_mount" type="fixed">
    <parent link="link7"/>
    <child link="tool"/>
    <origin xyz="0.08 0.01 -0.02" rpy="0.5 0.5 0.5"/>
  </joint>
  <link name="tool">
    <inertial>
      <origin xyz="0.03 -0.01 0.02" rpy="0.2 -0.1 0.6"/>
      <mass value="0.3"/>
      <inertia ixx="0.0004" ixy="0.00006" ixz="0.00003" iyy="0.0003" iyz="-0.00004" izz="0.00035"/>
    </inertial>
    <collision>
      <origin xyz="0.03 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.03"/></geometry>
    </collision>
  </link>

  <joint name="tip_mount" type="fixed">
    <parent link="tool"/>
    <child link="tip"/>
    <origin xyz="0.06 0.0 0.01" rpy="0 -0.3 0.2"/>
  </joint>
  <link name="tip"/>
</robot>
