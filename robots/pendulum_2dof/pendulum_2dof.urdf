<?xml version="1.0"?>
<!-- ukemi 2-DoF planar pendulum (Samy thesis, Fig. 3.10), fixed base, motion in the x-z plane.
     Both joints turn about -y, so a positive angle rotates +x toward +z:
     J0 = 0 is link0 horizontal along +x, J0 = pi/2 is link0 pointing up.
     Each link is 1 m long (along its local +x) with a 1 kg point mass at its tip. -->
<robot name="pendulum_2dof">
  <link name="world"/>
  <link name="link0">
    <inertial>
      <origin xyz="1 0 0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/>
    </inertial>
    <visual>
      <origin xyz="0.5 0 0" rpy="0 1.57079633 0"/>
      <geometry><cylinder radius="0.01" length="1"/></geometry>
      <material name="body_grey"><color rgba="0.8 0.8 0.82 1"/></material>
    </visual>
    <visual>
      <origin xyz="0 0 0" rpy="1.57079633 0 0"/>
      <geometry><cylinder radius="0.03" length="0.04"/></geometry>
      <material name="joint_grey"><color rgba="0.3 0.3 0.33 1"/></material>
    </visual>
    <visual>
      <origin xyz="1 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.05"/></geometry>
      <material name="accent_blue"><color rgba="0.15 0.35 0.75 1"/></material>
    </visual>
  </link>
  <joint name="J0" type="revolute">
    <parent link="world"/>
    <child link="link0"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="3.141592653589793" effort="60" velocity="100"/>
  </joint>
  <link name="link1">
    <inertial>
      <origin xyz="1 0 0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/>
    </inertial>
    <visual>
      <origin xyz="0.5 0 0" rpy="0 1.57079633 0"/>
      <geometry><cylinder radius="0.01" length="1"/></geometry>
      <material name="body_grey"><color rgba="0.8 0.8 0.82 1"/></material>
    </visual>
    <visual>
      <origin xyz="1 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.05"/></geometry>
      <material name="accent_blue"><color rgba="0.15 0.35 0.75 1"/></material>
    </visual>
    <collision name="tip">
      <origin xyz="1 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.02"/></geometry>
    </collision>
  </link>
  <joint name="J1" type="revolute">
    <parent link="link0"/>
    <child link="link1"/>
    <origin xyz="1 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="2.748893571891069" effort="60" velocity="100"/>
  </joint>
  <!-- Named point where the impact velocity is injected (massless, merged into link1). -->
  <link name="tip"/>
  <joint name="tip_fixed" type="fixed">
    <parent link="link1"/>
    <child link="tip"/>
    <origin xyz="1 0 0" rpy="0 0 0"/>
  </joint>
</robot>
