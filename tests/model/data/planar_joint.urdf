<?xml version="1.0"?>
<!-- Bad input for tests/model/urdf_test.cpp: a planar joint inside the tree (unsupported). -->
<robot name="planar_joint">
  <link name="base">
    <inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>
  </link>
  <link name="slab"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <joint name="slider" type="planar">
    <parent link="base"/>
    <child link="slab"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
</robot>
