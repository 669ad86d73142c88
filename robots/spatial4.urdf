<?xml version="1.0"?>
<!-- A small spatial test arm for underact (docs/spec.md, "Spatial arms"): a base yaw joint, a
     pitch joint about a horizontal axis (not parallel to the first), a prismatic joint sliding
     along link 2 and a roll joint about that direction; a camera fixed to link 2 (lumped into
     its body, turned by its rpy) and a tool frame fixed to link 4 (the tip), 4 cm off the roll
     axis so that the roll moves it. The pitch joint is passive: its <ros2_control> entry has
     state interfaces only. -->
<robot name="spatial4">
  <link name="base"/>
  <joint name="yaw" type="revolute">
    <parent link="base"/>
    <child link="l1"/>
    <origin xyz="0 0 0.1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="20" velocity="2"/>
    <dynamics damping="0.1" friction="0.05"/>
  </joint>
  <link name="l1">
    <inertial>
      <origin xyz="0 0 0.1"/>
      <mass value="1.5"/>
      <inertia ixx="0.008" ixy="0" ixz="0" iyy="0.008" iyz="0" izz="0.002"/>
    </inertial>
  </link>
  <joint name="pitch" type="revolute">
    <parent link="l1"/>
    <child link="l2"/>
    <origin xyz="0 0 0.2"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="0" velocity="2"/>
  </joint>
  <link name="l2">
    <inertial>
      <origin xyz="0.15 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.008" iyz="0" izz="0.008"/>
    </inertial>
  </link>
  <joint name="camera_mount" type="fixed">
    <parent link="l2"/>
    <child link="camera"/>
    <origin xyz="0.1 0 0.05" rpy="0 0 1.5707963267948966"/>
  </joint>
  <link name="camera">
    <inertial>
      <mass value="0.2"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0002" iyz="0" izz="0.0002"/>
    </inertial>
    <visual><geometry><mesh filename="meshes/camera.stl"/></geometry></visual>
  </link>
  <joint name="slide" type="prismatic">
    <parent link="l2"/>
    <child link="l3"/>
    <origin xyz="0.3 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.2" effort="50" velocity="0.5"/>
    <dynamics damping="2.0"/>
  </joint>
  <link name="l3">
    <inertial>
      <origin xyz="0.05 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.0002" ixy="0" ixz="0" iyy="0.0006" iyz="0" izz="0.0006"/>
    </inertial>
  </link>
  <joint name="roll" type="continuous">
    <parent link="l3"/>
    <child link="l4"/>
    <origin xyz="0.1 0 0"/>
    <axis xyz="1 0 0"/>
    <limit effort="5" velocity="4"/>
  </joint>
  <link name="l4">
    <inertial>
      <origin xyz="0.03 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.0002" ixy="0" ixz="0" iyy="0.0003" iyz="0" izz="0.0003"/>
    </inertial>
  </link>
  <joint name="tool_joint" type="fixed">
    <parent link="l4"/>
    <child link="tool"/>
    <origin xyz="0.06 0 0.04" rpy="0 1.5707963267948966 0"/>
  </joint>
  <link name="tool"/>
  <ros2_control name="spatial4" type="system">
    <joint name="yaw"><command_interface name="effort"/><state_interface name="position"/></joint>
    <joint name="pitch"><state_interface name="position"/></joint>
    <joint name="slide"><command_interface name="effort"/><state_interface name="position"/></joint>
    <joint name="roll"><command_interface name="effort"/><state_interface name="position"/></joint>
  </ros2_control>
</robot>
