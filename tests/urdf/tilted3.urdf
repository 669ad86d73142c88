<?xml version="1.0"?>
<!-- A three-link vertical arm whose frames are rotated and offset the ways real URDFs are:
     the mount is pitched and offset, joint frames are rolled by pi/2 so their z axis (the
     joint axis) lies along the world's y, joint origins turn about the axis (rpy), q2's axis
     points the other way (axis -1 in the spec), every centre of mass is off its link line and
     off the plane, inertial frames are rotated with products of inertia, a motor is fixed to
     link 2 (merged into it) and the tip is the fixed link "ee". q2 is passive: its
     <ros2_control> joint has no command interface. -->
<robot name="Tilted-3R arm">
  <link name="world"/>
  <joint name="mount" type="fixed">
    <parent link="world"/>
    <child link="base_link"/>
    <origin xyz="0.1 0.2 0.3" rpy="0 0.3 0"/>
  </joint>
  <link name="base_link">
    <collision><geometry><cylinder radius="0.05" length="0.1"/></geometry></collision>
  </link>
  <joint name="shoulder" type="revolute">
    <parent link="base_link"/>
    <child link="upper"/>
    <origin xyz="0 0.04 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-2.0" upper="2.5" effort="12" velocity="3"/>
    <dynamics damping="0.1" friction="0.05"/>
  </joint>
  <link name="upper">
    <inertial>
      <origin xyz="0.15 0.02 0.03" rpy="0.2 0.1 -0.3"/>
      <mass value="1.3"/>
      <inertia ixx="0.012" ixy="0.001" ixz="-0.0005" iyy="0.015" iyz="0.0008" izz="0.018"/>
    </inertial>
  </link>
  <joint name="elbow" type="continuous">
    <parent link="upper"/>
    <child link="fore"/>
    <origin xyz="0.3 0.05 0.01" rpy="0 0 0.4"/>
    <axis xyz="0 0 1"/>
    <limit effort="8" velocity="3"/>
  </joint>
  <link name="fore">
    <inertial>
      <origin xyz="0.2 -0.04 0.02" rpy="-0.1 0.25 0.05"/>
      <mass value="0.8"/>
      <inertia ixx="0.006" ixy="-0.0004" ixz="0.0003" iyy="0.009" iyz="-0.0002" izz="0.011"/>
    </inertial>
    <visual><geometry><box size="0.3 0.04 0.04"/></geometry></visual>
  </link>
  <joint name="motor_mount" type="fixed">
    <parent link="fore"/>
    <child link="motor"/>
    <origin xyz="0.3 0.02 0.05" rpy="0.4 0 0"/>
  </joint>
  <link name="motor">
    <inertial>
      <origin xyz="0 0 0.01"/>
      <mass value="0.2"/>
      <inertia ixx="0.0004" ixy="0" ixz="0" iyy="0.0004" iyz="0" izz="0.0003"/>
    </inertial>
  </link>
  <joint name="wrist" type="revolute">
    <parent link="fore"/>
    <child link="hand"/>
    <origin xyz="0.28 -0.03 0" rpy="-1.5707963267948966 0 0.3"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="4" velocity="3"/>
  </joint>
  <link name="hand">
    <inertial>
      <origin xyz="0.18 0.03 -0.02" rpy="0 0 0.2"/>
      <mass value="0.5"/>
      <inertia ixx="0.002" ixy="0.0001" ixz="0" iyy="0.003" iyz="0" izz="0.0035"/>
    </inertial>
  </link>
  <joint name="ee_joint" type="fixed">
    <parent link="hand"/>
    <child link="ee"/>
    <origin xyz="0.25 0 0.04"/>
  </joint>
  <link name="ee"/>
  <ros2_control name="arm" type="system">
    <hardware><plugin>mock_components/GenericSystem</plugin></hardware>
    <joint name="shoulder"><command_interface name="effort"/><state_interface name="position"/></joint>
    <joint name="elbow"><state_interface name="position"/></joint>
    <joint name="wrist"><command_interface name="effort"/><state_interface name="position"/></joint>
  </ros2_control>
</robot>
