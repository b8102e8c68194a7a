<?xml version="1.0"?>
<!-- Test tree for robot init's refusals (models/README.md): four 3-joint legs ending in shanks without collision geometry, no foot frames: nothing says where the feet are. -->
<robot name="no_feet">
  <link name="torso"><inertial><origin xyz="0 0 0"/><mass value="10"/><inertia ixx="0.0833" ixy="0" ixz="0" iyy="0.3083" iyz="0" izz="0.375"/></inertial><collision><geometry><box size="0.6 0.3 0.1"/></geometry></collision></link>
  <link name="lf_hip_link"><inertial><origin xyz="0 0 0"/><mass value="0.5"/><inertia ixx="0.0004" ixy="0" ixz="0" iyy="0.0006" iyz="0" izz="0.0006"/></inertial></link>
  <link name="lf_thigh"><inertial><origin xyz="0 0 -0.125"/><mass value="1"/><inertia ixx="0.0053" ixy="0" ixz="0" iyy="0.0053" iyz="0" izz="0.0004"/></inertial><collision><origin xyz="0 0 -0.125"/><geometry><cylinder radius="0.025" length="0.25"/></geometry></collision></link>
  <link name="lf_shank"><inertial><origin xyz="0 0 -0.125"/><mass value="0.3"/><inertia ixx="0.0016" ixy="0" ixz="0" iyy="0.0016" iyz="0" izz="3e-05"/></inertial></link>
  <joint name="lf_abad" type="revolute"><parent link="torso"/><child link="lf_hip_link"/><origin xyz="0.25 0.15 0"/><axis xyz="1 0 0"/><limit lower="-2" upper="2" effort="60" velocity="20"/></joint>
  <joint name="lf_hip" type="revolute"><parent link="lf_hip_link"/><child link="lf_thigh"/><origin xyz="0 0 0"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="60" velocity="20"/></joint>
  <joint name="lf_knee" type="revolute"><parent link="lf_thigh"/><child link="lf_shank"/><origin xyz="0 0 -0.25"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="60" velocity="20"/></joint>
  <link name="rf_hip_link"><inertial><origin xyz="0 0 0"/><mass value="0.5"/><inertia ixx="0.0004" ixy="0" ixz="0" iyy="0.0006" iyz="0" izz="0.0006"/></inertial></link>
  <link name="rf_thigh"><inertial><origin xyz="0 0 -0.125"/><mass value="1"/><inertia ixx="0.0053" ixy="0" ixz="0" iyy="0.0053" iyz="0" izz="0.0004"/></inertial><collision><origin xyz="0 0 -0.125"/><geometry><cylinder radius="0.025" length="0.25"/></geometry></collision></link>
  <link name="rf_shank"><inertial><origin xyz="0 0 -0.125"/><mass value="0.3"/><inertia ixx="0.0016" ixy="0" ixz="0" iyy="0.0016" iyz="0" izz="3e-05"/></inertial></link>
  <joint name="rf_abad" type="revolute"><parent link="torso"/><child link="rf_hip_link"/><origin xyz="0.25 -0.15 0"/><axis xyz="1 0 0"/><limit lower="-2" upper="2" effort="60" velocity="20"/></joint>
  <joint name="rf_hip" type="revolute"><parent link="rf_hip_link"/><child link="rf_thigh"/><origin xyz="0 0 0"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="60" velocity="20"/></joint>
  <joint name="rf_knee" type="revolute"><parent link="rf_thigh"/><child link="rf_shank"/><origin xyz="0 0 -0.25"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="60" velocity="20"/></joint>
  <link name="lh_hip_link"><inertial><origin xyz="0 0 0"/><mass value="0.5"/><inertia ixx="0.0004" ixy="0" ixz="0" iyy="0.0006" iyz="0" izz="0.0006"/></inertial></link>
  <link name="lh_thigh"><inertial><origin xyz="0 0 -0.125"/><mass value="1"/><inertia ixx="0.0053" ixy="0" ixz="0" iyy="0.0053" iyz="0" izz="0.0004"/></inertial><collision><origin xyz="0 0 -0.125"/><geometry><cylinder radius="0.025" length="0.25"/></geometry></collision></link>
  <link name="lh_shank"><inertial><origin xyz="0 0 -0.125"/><mass value="0.3"/><inertia ixx="0.0016" ixy="0" ixz="0" iyy="0.0016" iyz="0" izz="3e-05"/></inertial></link>
  <joint name="lh_abad" type="revolute"><parent link="torso"/><child link="lh_hip_link"/><origin xyz="-0.25 0.15 0"/><axis xyz="1 0 0"/><limit lower="-2" upper="2" effort="60" velocity="20"/></joint>
  <joint name="lh_hip" type="revolute"><parent link="lh_hip_link"/><child link="lh_thigh"/><origin xyz="0 0 0"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="60" velocity="20"/></joint>
  <joint name="lh_knee" type="revolute"><parent link="lh_thigh"/><child link="lh_shank"/><origin xyz="0 0 -0.25"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="60" velocity="20"/></joint>
  <link name="rh_hip_link"><inertial><origin xyz="0 0 0"/><mass value="0.5"/><inertia ixx="0.0004" ixy="0" ixz="0" iyy="0.0006" iyz="0" izz="0.0006"/></inertial></link>
  <link name="rh_thigh"><inertial><origin xyz="0 0 -0.125"/><mass value="1"/><inertia ixx="0.0053" ixy="0" ixz="0" iyy="0.0053" iyz="0" izz="0.0004"/></inertial><collision><origin xyz="0 0 -0.125"/><geometry><cylinder radius="0.025" length="0.25"/></geometry></collision></link>
  <link name="rh_shank"><inertial><origin xyz="0 0 -0.125"/><mass value="0.3"/><inertia ixx="0.0016" ixy="0" ixz="0" iyy="0.0016" iyz="0" izz="3e-05"/></inertial></link>
  <joint name="rh_abad" type="revolute"><parent link="torso"/><child link="rh_hip_link"/><origin xyz="-0.25 -0.15 0"/><axis xyz="1 0 0"/><limit lower="-2" upper="2" effort="60" velocity="20"/></joint>
  <joint name="rh_hip" type="revolute"><parent link="rh_hip_link"/><child link="rh_thigh"/><origin xyz="0 0 0"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="60" velocity="20"/></joint>
  <joint name="rh_knee" type="revolute"><parent link="rh_thigh"/><child link="rh_shank"/><origin xyz="0 0 -0.25"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="60" velocity="20"/></joint>
</robot>
