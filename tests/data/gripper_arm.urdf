<?xml version="1.0"?>
<!--
  gripper_arm: models/test/pendulum2.urdf with a gripper hanging from its lower link by a fixed
  joint, whose inertia breaks the triangle inequality by 3 % (izz = 1.03 (ixx + iyy)), as a
  gripper of the TALOS URDF does. All data invented.
  - Chain base -> tip: the gripper is off the chain, lumped as given into the body of link
    'lower' with a warning; the result is the model of gripper_arm_lumped.urdf, where that
    lumping is done by hand (tests/correctness/test_inertia_policy.cpp).
  - Chain base -> gripper: the gripper is on the chain, an error unless --accept-inertia gripper.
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
      <origin xyz="0 0 -0.2" rpy="0 0.15 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.0085" ixy="0" ixz="-0.0001" iyy="0.0086" iyz="0" izz="0.0004"/>
    </inertial>
  </link>
  <joint name="tip_joint" type="fixed">
    <parent link="lower"/>
    <child link="tip"/>
    <origin xyz="0 0 -0.4" rpy="0 0 0"/>
  </joint>
  <link name="tip"/>
  <joint name="gripper_joint" type="fixed">
    <parent link="lower"/>
    <child link="gripper"/>
    <origin xyz="0.02 0 -0.35" rpy="0 0 0"/>
  </joint>
  <!-- izz = 1.03 (ixx + iyy): the triangle inequality broken by 3 %. -->
  <link name="gripper">
    <inertial>
      <origin xyz="0 0 -0.02" rpy="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.000206"/>
    </inertial>
  </link>
</robot>
