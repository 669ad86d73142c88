<?xml version="1.0"?>
<!-- A three-lin<?xml version="1.0"?>
<!-- U-ARM (robots/uarm2.yaml) as a URDF: a vertical arm, it q2's axis
     points the other way (axis -1 in the spec), every centres joints turning aboumass value="1.06"/>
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
      <inertia ixx="0.001" ixy="0" ixz="0" iyk vertical arm whose frames are rotated and offset the ways real URDFs are:
     the mount is pitched and offset, joint frames are rolled by pi/2 so their z axis (the
     joint axis) lies along the world's y, joint origins turn about the axis (rpy), q2's axis
     points the othey="0.020" iyz="0" izz="0.020"/>
    </inertial>
  </link>
  <joint name="tip_joint" type<inertial>    <parent link="link2"/>
    <child link="tip"/>
    <origin xyz=<visual><geometry><box size="0.26 0.02 0.02"/></geometry></visual>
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
      <inerways real URDFs are:
     the mount is pitched and offset, joint fra»»»»»»»»»»»»»»»»»»»»»»»»»»»»»»»»»»»»»»»»»»»»»»»»»»»»»»»»r way (axis -1 in the spec), every centre of mass is off its link o it) and the tip is the fixed link "ee". q2 is passive: its
     <ros2_control> joint has np command interface. -->
<robot naÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇÇme="Tilted-3R arm">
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
  »»»»»»»»»»»»»»»»»»»»»»»»»»»»»»»    <origin xyz="0.15 0.02 0.03" rpy="0.2 0.1 -0.3"/>
    »» »