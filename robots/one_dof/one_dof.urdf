<?xml version="1.0"?>
<!-- ukemi 1-DoF analysis robot: a 1 kg point mass on a vertical prismatic joint (fixed base). -->
<robot name="one_dof">
  <link name="world"/>
  <link name="mass">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.05"/></geometry>
      <material name="accent_blue"><color rgba="0.15 0.35 0.75 1"/></material>
    </visual>
  </link>
  <joint name="Z" type="prismatic">
    <parent link="world"/>
    <child link="mass"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.0" upper="1.0" effort="60" velocity="100"/>
  </joint>
</robot>
