<?xml version="1.0"?>
<!-- A small spatial arm for the examples: a base yaw joint and two pitch joints (shoulder and
     elbow) about horizontal axes, a tool frame fixed to the last link (the tip). The shoulder
     is passive (a failed joint held by its brake): its <ros2_control> entry has state
     interfaces only. The values are plausible, not a real arm's. -->
<robot name="arm3d">
  <link name="base"/>
  <joint name="yaw" type="revolute">
    <parent link="base"/>
    <child link="l1"/>
    <origin xyz="0 0 0.1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="20" velocity="2"/>
  </joint>
  <link name="l1">
    <inertial>
      <origin xyz="0 0 0.1"/>
      <mass value="1.5"/>
      <inertia ixx="0.008" ixy="0" ixz="0" iyy="0.008" iyz="0" izz="0.002"/>
    </inertial>
  </link>
  <joint name="shoulder" type="revolute">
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
  <joint name="elbow" type="revolute">
    <parent link="l2"/>
    <child link="l3"/>
    <origin xyz="0.3 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="10" velocity="3"/>
  </joint>
  <link name="l3">
    <inertial>
      <origin xyz="0.12 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.003" iyz="0" izz="0.003"/>
    </inertial>
  </link>
  <joint name="tool_mount" type="fixed">
    <parent link="l3"/>
    <child link="tool"/>
    <origin xyz="0.25 0 0"/>
  </joint>
  <link name="tool"/>
  <ros2_control name="arm3d" type="system">
    <joint name="yaw"><command_interface name="effort"/><state_interface name="position"/></joint>
    <joint name="shoulder"><state_interface name="position"/></joint>
    <joint name="elbow"><command_interface name="effort"/><state_interface name="position"/></joint>
  </ros2_control>
</robot>
