<?xml version="1.0"?>
<!--
  gripper_arm_lumped: gripper_arm.urdf with its gripper lumped into link 'lower' by hand (the
  gripper's mass, centre of mass and inertia as given, moved to lower's centre of mass with the
  parallel-axis theorem; lower's inertia frame, pitched by 0.15 rad, turned to the link frame).
  The composite is a rigid body's inertia (principal moments 0.000825, 0.012776, 0.013095), so
  the model of gripper_arm.urdf, base -> tip, must equal this file's.
-->
<robot name="gripper_arm">
  <link name="base">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.004" ixy="0" ixz="0" iyy="0.005" iyz="0" izz="0.003"/>
    </inertial>
  </link>
  <joint name="shoulder" type="revolute">
    <parent link="base"/>
    <child link="upper"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="30" velocity="6"/>
  </joint>
  <link name="upper">
    <inertial>
      <origin xyz="0.01 0 -0.25" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.0212" ixy="0" ixz="0.0002" iyy="0.0214" iyz="0" izz="0.0009"/>
    </inertial>
  </link>
  <joint name="elbow" type="revolute">
    <parent link="upper"/>
    <child link="lower"/>
    <origin xyz="0.03 0 -0.5" rpy="0 0.2 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="2.6" effort="20" velocity="8"/>
  </joint>
  <link name="lower">
    <inertial>
      <origin xyz="0.005 0 -0.2425" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.01272456076029257" ixy="0" ixz="-0.00078239048589098575" iyy="0.013095" iyz="0"
               izz="0.00087643923970742959"/>
    </inertial>
  </link>
  <joint name="tip_joint" type="fixed">
    <parent link="lower"/>
    <child link="tip"/>
    <origin xyz="0 0 -0.4" rpy="0 0 0"/>
  </joint>
  <link name="tip"/>
</robot>
