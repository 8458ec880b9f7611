<?xml version="1.0"?>
<!--
  hostile_names_utf8: tests/golden/hostile_names.urdf without its invalid UTF-8 bytes, so that a
  trajectory file (JSON, always UTF-8) can name its joints and links: newlines followed by
  #error, trailing backslashes, */, ??/, a carriage return and control bytes in every name. The
  dynamics are pendulum2's; safeplan compiles its kernels just in time.
-->
<robot name="pendulum2&#10;#error robot name ??/ \">
  <link name="base&#10;#error root link \">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.004" ixy="0" ixz="0" iyy="0.005" iyz="0" izz="0.003"/>
    </inertial>
  </link>
  <joint name="shoulder&#10;#error joint name */ ??/" type="revolute">
    <parent link="base&#10;#error root link \"/>
    <child link="upper */ /* ??="/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="30" velocity="6"/>
  </joint>
  <link name="upper */ /* ??=">
    <inertial>
      <origin xyz="0.01 0 -0.25" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.0212" ixy="0" ixz="0.0002" iyy="0.0214" iyz="0" izz="0.0009"/>
    </inertial>
  </link>
  <joint name="elbow &#1;[31m \" type="revolute">
    <parent link="upper */ /* ??="/>
    <child link="lower&#13;"/>
    <origin xyz="0.03 0 -0.5" rpy="0 0.2 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="2.6" effort="20" velocity="8"/>
  </joint>
  <link name="lower&#13;">
    <inertial>
      <origin xyz="0 0 -0.2" rpy="0 0.15 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.0085" ixy="0" ixz="-0.0001" iyy="0.0086" iyz="0" izz="0.0004"/>
    </inertial>
  </link>
  <joint name="tip_joint&#10;}" type="fixed">
    <parent link="lower&#13;"/>
    <child link="tip ??/"/>
    <origin xyz="0 0 -0.4" rpy="0 0 0"/>
  </joint>
  <link name="tip ??/"/>
</robot>
