<?xml version="1.0"?>
<!-- The three-link arm of robots/arm3.yaml as a URDF with ROS 1 transmissions: q1 and q2 have
     an actuator, q3 has none (passive, braked). Axes along the world's -y: a vertical arm. -->
<robot name="arm3">
  <link name="base_link"/>
  <joint name="q1" type="continuous">
    <parent link="base_link"/>
    <child link="link1"/>
    <axis xyz="0 -1 0"/>
  </joint>
  <link name="link1">
    <inertial>
      <origin xyz="0.12 0 0"/>
      <mass value="1.06"/>
      <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.031" iyz="0" izz="0.031"/>
    </inertial>
  </link>
  <joint name="q2" type="continuous">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0.26 0 0"/>
    <axis xyz="0 -1 0"/>
  </joint>
  <link name="link2">
    <inertial>
      <origin xyz="0.12 0 0"/>
      <mass value="1.06"/>
      <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.031" iyz="0" izz="0.031"/>
    </inertial>
  </link>
  <joint name="q3" type="continuous">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0.26 0 0"/>
    <axis xyz="0 -1 0"/>
  </joint>
  <link name="link3">
    <inertial>
      <origin xyz="0.25 0 0"/>
      <mass value="0.29"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.020" iyz="0" izz="0.020"/>
    </inertial>
  </link>
  <joint name="tool" type="fixed">
    <parent link="link3"/>
    <child link="tool0"/>
    <origin xyz="0.29 0 0"/>
  </joint>
  <link name="tool0"/>
  <transmission name="t1">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="q1"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="m1"><mechanicalReduction>1</mechanicalReduction></actuator>
  </transmission>
  <transmission name="t2">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="q2"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="m2"><mechanicalReduction>1</mechanicalReduction></actuator>
  </transmission>
</robot>
