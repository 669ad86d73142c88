<?xml version="1.0"?>
<!-- U-ARM (robots/uarm2.yaml) as a URDF: a vertical arm, its joints turning about the world's
     -y, so that seen from -y (the first axis towards the viewer) x is to the right and z up.
     q2 is passive: its <ros2_control> joint has state interfaces only. -->
<robot name="UArm2">
  <link name="world"/>
  <joint name="mount" type="fixed">
    <parent link="world"/>
    <child link="base_link"/>
    <origin xyz="0 0 0.5" rpy="0 0 0"/>
  </joint>
  <link name="base_link">
    <visual><geometry><box size="0.1 0.1 0.1"/></geometry></visual>
  </link>
  <joint name="q1" type="continuous">
    <parent link="base_link"/>
    <child link="link1"/>
    <origin xyz="0 0.05 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
  </joint>
  <link name="link1">
    <inertial>
      <origin xyz="0.12 0 0" rpy="0 0 0"/>
      <mass value="1.06"/>
      <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.031" iyz="0" izz="0.031"/>
    </inertial>
    <visual><geometry><box size="0.26 0.02 0.02"/></geometry></visual>
  </link>
  <joint name="q2" type="continuous">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0.26 0.03 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
  </joint>
  <link name="link2">
    <inertial>
      <origin xyz="0.25 0 0" rpy="0 0 0"/>
      <mass value="0.29"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.020" iyz="0" izz="0.020"/>
    </inertial>
  </link>
  <joint name="tip_joint" type="fixed">
    <parent link="link2"/>
    <child link="tip"/>
    <origin xyz="0.29 0 0"/>
  </joint>
  <link name="tip"/>
  <ros2_control name="uarm" type="system">
    <hardware><plugin>mock_components/GenericSystem</plugin></hardware>
    <joint name="q1">
      <command_interface name="effort"/>
      <state_interface name="position"/>
      <state_interface name="velocity"/>
    </joint>
    <joint name="q2">
      <state_interface name="position"/>
      <state_interface name="velocity"/>
    </joint>
  </ros2_control>
</robot>
