<?xml version="1.0"?>
<!--
  Fujitsu HOAP-3 humanoid (about 0.6 m, 8.80 kg): the 12 leg joints are
  revolute; the body-pitch, head and arm joints are fixed at 0 (arms hanging
  straight down at the sides).

  SOURCES
    All figures not marked "assumed" are from the HOAP-3 instruction manual,
    as reproduced in public robotics code: mass properties (masses, centres
    of mass, inertias) p. 6-4; link lengths p. 6-5; joint position and
    torque limits from the same manual. models/hoap3/README.md (beside
    this file) lists every figure with its source and assumption.

  FRAMES
    Every link frame has x forward, y left, z up at the zero configuration
    (legs straight down). The root link `pelvis` has its origin midway
    between the two hip centres; the hip centres are at y = +0.039 (left)
    and y = -0.039 (right). The waist/body-pitch joint point (frame `waist`)
    is at (0.035, 0, 0.055) in `pelvis`: the hip axes are 0.055 below and
    0.035 behind it (p. 6-5). Each joint frame sits on its joint's axes:
    hip yaw, roll and pitch meet at the hip centre; ankle pitch and roll
    meet at the ankle axes point. `l_sole` / `r_sole` lie on the sole plane
    0.040 directly below the ankle axes point, axes as `pelvis` at zero.

  LINK LENGTHS (m, p. 6-5)
    thigh (hip pitch to knee) 0.105; shank (knee to ankle) 0.105; ankle axes
    to sole 0.040; hip lateral offset 0.039; waist joint to shoulder line
    0.125; shoulder line to head joint 0.103. Sole at z = -0.250 in pelvis.

  MASSES (kg, p. 6-4)
    per leg: hip yaw link 0.0587, hip roll link 0.210, thigh 0.519,
    shank 0.328, ankle link (pitch-to-roll) 0.195, foot 0.154 = 1.4647.
    waist 0.417, chest 3.26, neck (head lower) 0.071, head (upper) 0.412,
    per arm 0.210 + 0.234 + 0.1965 + 0.216 = 0.8565. `pelvis` and the soles
    are massless. Total 8.8024; above the hip pitch axes (upper body plus
    both hip yaw and hip roll links) 6.4104.

  INERTIAS (about the centre of mass, kg mm2 in the manual, kg m2 here)
    The manual gives each diagonal in the link's Denavit-Hartenberg frame.
    The pitch moment (about y here) and the mass are kept exact. For the
    leg links the DH z axis is the pitch axis and DH x runs along the link,
    so DH (x, y, z) maps to (z, x, y) here: thigh (333, 714, 669) gives
    ixx 714, iyy 669, izz 333; shank (211, 332, 274) gives ixx 332,
    iyy 274, izz 211; ankle link (64, 53, 53) gives ixx 53, iyy 53,
    izz 64. The foot's pitch moment is its second entry, so for the flat
    foot (219, 178, 82) gives izz 219, iyy 178, ixx 82 (largest about the
    vertical, as for a plate). Chest (12195, 17564, 15671), waist
    (661, 642, 170), head lower (69, 64, 33) and head upper (552, 732, 682)
    are taken as (ixx, iyy, izz) in order. The small published products of
    inertia (under 5 % of the diagonal) are set to 0 (assumed). Every
    inertia here is positive definite and satisfies the triangle
    inequality as given: no moment needed adjusting.

  FOOT SPLIT
    The manual's combined foot (ankle link + foot, 0.349 kg) has its centre
    of mass about 12.9 mm below and 5 mm ahead of the ankle axes, and the
    lumped pitch inertia 3.07e-4 kg m2. Split (assumed) vertically: ankle
    link centre of mass (5, 0, 0.2) mm and foot (5, 0, -29.49) mm from the
    ankle axes point, which reproduces both the combined centre of mass and
    the lumped pitch inertia (53 + 178 + 75.8 = 306.8 kg mm2).

  JOINT SIGN CONVENTIONS AND LIMITS
    All leg axes point along +x, +y or +z of the link frames, identical for
    both legs: hip yaw +z, hip roll +x, hip pitch, knee and ankle pitch +y,
    ankle roll +x. Rotation is right-handed about the axis. The manual's
    limits are read in this convention (assumed); it makes them physically
    consistent:
      knee [-1, 130] deg: positive bends the knee (the foot moves backward).
      hip pitch [-82, 71] deg: positive swings the thigh backward, so the
        thigh swings forward by up to 82 deg (same sense as the knee, as in
        the manual's parallel DH pitch axes).
      ankle pitch [-61, 61] deg: positive lowers the toe.
      ankle roll [-25, 25] deg: positive raises the foot's +y (left) edge.
      hip yaw left [-31, 91], right [-91, 31] deg: positive turns the toe
        to the left, so both legs turn outward by up to 91 deg and inward
        by up to 31 deg (mirror images).
      hip roll left [-21, 31], right [-31, 21] deg: positive moves the foot
        towards +y, so both legs open outward by up to 31 deg and inward by
        up to 21 deg (mirror images).
    The limits are written in radians as the nearest double to
    deg * pi / 180: 130 = 2.2689280275926285, 91 = 1.5882496193148399,
    82 = 1.43116998663535, 71 = 1.239183768915974,
    61 = 1.064650843716541, 31 = 0.5410520681182421,
    25 = 0.4363323129985824, 21 = 0.3665191429188092,
    1 = 0.017453292519943295.

  EFFORT AND VELOCITY
    effort = the manual's PEAK torque (N m): hip yaw 3, hip roll 4.5, hip
    pitch 3, knee 4.5, ankle pitch 4.5, ankle roll 3. The RATED figures are
    hip yaw 1.5, hip roll 2, hip pitch 1.5, knee 2, ankle pitch 2, ankle
    roll 1.5; which of the two the reference paper used is not stated, so
    using the peak values is assumed. velocity = 5 rad/s for every joint
    (assumed: not published; the figure a public HOAP-2 model uses).

  ASSUMPTIONS (everything below is assumed, not published)
    - The chest centre of mass (-49.5, 0.9, 84.2) mm is taken relative to
      the waist/body-pitch joint point (the manual does not say whether the
      origin is that joint or the hip centre). The body-pitch joint is
      locked at 0.
    - Thigh and shank centre-of-mass sagittal offsets (6 and 5 mm) are
      taken forward (+x); lateral offsets of all leg links are 0.
    - Hip yaw link centre of mass 0.020 above the hip centre, hip roll link
      centre of mass at the hip centre; both inertias are solid boxes
      (not published).
    - Waist centre of mass 0.025 above the hip centres, midway between them.
    - Shoulders and head joint are placed at x = -0.0495 from the waist
      joint (on the chest centre of mass); shoulders at y = +-0.111
      (ARM_LINK1 read as the shoulder offset), elbow 0.111 below the
      shoulder (ARM_LINK2). Arm centres of mass 0.030, 0.070, 0.100 and
      0.216 below the shoulder line, giving each arm's centre of mass 0.104
      below it (within the 0.1 to 0.2 m of README.md); arm inertias are
      solid boxes and cylinders.
    - HEAD_LINK2 = 0.015 read as the head yaw-to-pitch distance; head lower
      and upper centres of mass 0.0075 and 0.055 above the head joint.
    - The foot split above; the head, neck, arm and body-pitch joints are
      locked at 0.
    - With all this, everything above the hip pitch axes has its centre of
      mass 0.118 above the hip axis and 12 mm behind it (README.md allows
      0.10 to 0.125 above and 7 to 25 mm behind).

  VISUAL / COLLISION
    Boxes and cylinders only, for display and contact; they carry no mass
    and do not affect the dynamics.
-->
<robot name="hoap3">
  <material name="hoap3_white"><color rgba="0.92 0.92 0.92 1"/></material>
  <material name="hoap3_blue"><color rgba="0.15 0.30 0.70 1"/></material>
  <material name="hoap3_dark"><color rgba="0.20 0.20 0.22 1"/></material>

  <!-- ===== Pelvis (root): origin midway between the two hip centres, massless. ===== -->
  <link name="pelvis">
    <visual>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <geometry><box size="0.06 0.12 0.04"/></geometry>
      <material name="hoap3_white"/>
    </visual>
  </link>

  <!-- ===== Upper body: fixed joints, 5.873 kg in all. ===== -->
  <!-- Waist/body-pitch joint point: 0.035 ahead of and 0.055 above the hip centres (p. 6-5). -->
  <joint name="waist_joint" type="fixed">
    <parent link="pelvis"/>
    <child link="waist"/>
    <origin xyz="0.035 0 0.055" rpy="0 0 0"/>
  </joint>
  <link name="waist">
    <!-- mass p. 6-4; inertia (661, 642, 170) kg mm2 taken as (x, y, z); centre of mass assumed 0.025 above the hip centres, midway between them -->
    <inertial>
      <origin xyz="-0.035 0 -0.03" rpy="0 0 0"/>
      <mass value="0.417"/>
      <inertia ixx="0.000661" ixy="0" ixz="0" iyy="0.000642" iyz="0" izz="0.00017"/>
    </inertial>
    <visual>
      <origin xyz="-0.035 0 -0.03" rpy="0 0 0"/>
      <geometry><box size="0.07 0.1 0.03"/></geometry>
      <material name="hoap3_dark"/>
    </visual>
  </link>
  <!-- HOAP-3 body-pitch joint, locked at 0 (assumed): the chest frame is the waist frame. -->
  <joint name="body_pitch" type="fixed">
    <parent link="waist"/>
    <child link="chest"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="chest">
    <!-- p. 6-4: centre of mass (-49.5, 0.9, 84.2) mm from the body-pitch joint (that origin is assumed), inertia diagonal in x forward / z up; the manual's small products of inertia (under 5 % of the diagonal) are set to 0 (assumed), as for every link -->
    <inertial>
      <origin xyz="-0.0495 0.0009 0.0842" rpy="0 0 0"/>
      <mass value="3.26"/>
      <inertia ixx="0.012195" ixy="0" ixz="0" iyy="0.017564" iyz="0" izz="0.015671"/>
    </inertial>
    <visual>
      <origin xyz="-0.0495 0 0.085" rpy="0 0 0"/>
      <geometry><box size="0.1 0.16 0.15"/></geometry>
      <material name="hoap3_white"/>
    </visual>
    <collision>
      <origin xyz="-0.0495 0 0.085" rpy="0 0 0"/>
      <geometry><box size="0.1 0.16 0.15"/></geometry>
    </collision>
  </link>
  <!-- Head joint 0.125 + 0.103 above the waist joint (p. 6-5); x placed on the chest centre of mass (assumed). Locked at 0. -->
  <joint name="head_yaw" type="fixed">
    <parent link="chest"/>
    <child link="neck"/>
    <origin xyz="-0.0495 0 0.228" rpy="0 0 0"/>
  </joint>
  <link name="neck">
    <!-- head lower link, p. 6-4; inertia (69, 64, 33) as (x, y, z); centre of mass assumed midway along HEAD_LINK2 -->
    <inertial>
      <origin xyz="0 0 0.0075" rpy="0 0 0"/>
      <mass value="0.071"/>
      <inertia ixx="6.9e-05" ixy="0" ixz="0" iyy="6.4e-05" iyz="0" izz="3.3e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0075" rpy="0 0 0"/>
      <geometry><cylinder radius="0.015" length="0.015"/></geometry>
      <material name="hoap3_dark"/>
    </visual>
  </link>
  <!-- HEAD_LINK2 = 0.015 read as the head yaw-to-pitch distance (assumed). Locked at 0. -->
  <joint name="head_pitch" type="fixed">
    <parent link="neck"/>
    <child link="head"/>
    <origin xyz="0 0 0.015" rpy="0 0 0"/>
  </joint>
  <link name="head">
    <!-- head upper link, p. 6-4; inertia (552, 732, 682) as (x, y, z); centre of mass assumed 0.040 above the head pitch axis -->
    <inertial>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <mass value="0.412"/>
      <inertia ixx="0.000552" ixy="0" ixz="0" iyy="0.000732" iyz="0" izz="0.000682"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.045" rpy="0 0 0"/>
      <geometry><box size="0.09 0.09 0.08"/></geometry>
      <material name="hoap3_white"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.045" rpy="0 0 0"/>
      <geometry><box size="0.09 0.09 0.08"/></geometry>
    </collision>
  </link>

  <!-- ===== Left arm, hanging straight down, all joints locked at 0 (arm data: assumed placement) ===== -->
  <!-- Shoulder on the shoulder line 0.125 above the waist joint (p. 6-5); y = +0.111 reads ARM_LINK1 as the shoulder offset and x = chest centre of mass (both assumed). -->
  <joint name="l_shoulder_pitch" type="fixed">
    <parent link="chest"/>
    <child link="l_shoulder_pitch_link"/>
    <origin xyz="-0.0495 0.111 0.125" rpy="0 0 0"/>
  </joint>
  <link name="l_shoulder_pitch_link">
    <!-- mass p. 6-4; centre of mass and inertia (solid box) assumed -->
    <inertial>
      <origin xyz="0 0 -0.03" rpy="0 0 0"/>
      <mass value="0.21"/>
      <inertia ixx="8.75e-05" ixy="0" ixz="0" iyy="7.175e-05" iyz="0" izz="7.175e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.03" rpy="0 0 0"/>
      <geometry><cylinder radius="0.02" length="0.05"/></geometry>
      <material name="hoap3_blue"/>
    </visual>
  </link>
  <joint name="l_shoulder_roll" type="fixed">
    <parent link="l_shoulder_pitch_link"/>
    <child link="l_shoulder_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="l_shoulder_roll_link">
    <!-- mass p. 6-4; centre of mass and inertia (solid cylinder) assumed -->
    <inertial>
      <origin xyz="0 0 -0.07" rpy="0 0 0"/>
      <mass value="0.234"/>
      <inertia ixx="9.36e-05" ixy="0" ixz="0" iyy="9.36e-05" iyz="0" izz="4.68e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.07" rpy="0 0 0"/>
      <geometry><cylinder radius="0.02" length="0.06"/></geometry>
      <material name="hoap3_blue"/>
    </visual>
  </link>
  <joint name="l_arm_yaw" type="fixed">
    <parent link="l_shoulder_roll_link"/>
    <child link="l_upper_arm"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="l_upper_arm">
    <!-- mass p. 6-4; centre of mass and inertia (solid cylinder) assumed -->
    <inertial>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <mass value="0.1965"/>
      <inertia ixx="0.0001244" ixy="0" ixz="0" iyy="0.0001244" iyz="0" izz="3.93e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.02" length="0.08"/></geometry>
      <material name="hoap3_blue"/>
    </visual>
  </link>
  <!-- Elbow 0.111 below the shoulder (ARM_LINK2, assumed reading). -->
  <joint name="l_elbow" type="fixed">
    <parent link="l_upper_arm"/>
    <child link="l_forearm"/>
    <origin xyz="0 0 -0.111" rpy="0 0 0"/>
  </joint>
  <link name="l_forearm">
    <!-- mass p. 6-4; centre of mass and inertia (solid cylinder) assumed -->
    <inertial>
      <origin xyz="0 0 -0.105" rpy="0 0 0"/>
      <mass value="0.216"/>
      <inertia ixx="0.0002808" ixy="0" ixz="0" iyy="0.0002808" iyz="0" izz="4.32e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.105" rpy="0 0 0"/>
      <geometry><cylinder radius="0.02" length="0.12"/></geometry>
      <material name="hoap3_blue"/>
    </visual>
  </link>

  <!-- ===== Right arm, hanging straight down, all joints locked at 0 (arm data: assumed placement) ===== -->
  <!-- Shoulder on the shoulder line 0.125 above the waist joint (p. 6-5); y = -0.111 reads ARM_LINK1 as the shoulder offset and x = chest centre of mass (both assumed). -->
  <joint name="r_shoulder_pitch" type="fixed">
    <parent link="chest"/>
    <child link="r_shoulder_pitch_link"/>
    <origin xyz="-0.0495 -0.111 0.125" rpy="0 0 0"/>
  </joint>
  <link name="r_shoulder_pitch_link">
    <!-- mass p. 6-4; centre of mass and inertia (solid box) assumed -->
    <inertial>
      <origin xyz="0 0 -0.03" rpy="0 0 0"/>
      <mass value="0.21"/>
      <inertia ixx="8.75e-05" ixy="0" ixz="0" iyy="7.175e-05" iyz="0" izz="7.175e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.03" rpy="0 0 0"/>
      <geometry><cylinder radius="0.02" length="0.05"/></geometry>
      <material name="hoap3_blue"/>
    </visual>
  </link>
  <joint name="r_shoulder_roll" type="fixed">
    <parent link="r_shoulder_pitch_link"/>
    <child link="r_shoulder_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="r_shoulder_roll_link">
    <!-- mass p. 6-4; centre of mass and inertia (solid cylinder) assumed -->
    <inertial>
      <origin xyz="0 0 -0.07" rpy="0 0 0"/>
      <mass value="0.234"/>
      <inertia ixx="9.36e-05" ixy="0" ixz="0" iyy="9.36e-05" iyz="0" izz="4.68e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.07" rpy="0 0 0"/>
      <geometry><cylinder radius="0.02" length="0.06"/></geometry>
      <material name="hoap3_blue"/>
    </visual>
  </link>
  <joint name="r_arm_yaw" type="fixed">
    <parent link="r_shoulder_roll_link"/>
    <child link="r_upper_arm"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="r_upper_arm">
    <!-- mass p. 6-4; centre of mass and inertia (solid cylinder) assumed -->
    <inertial>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <mass value="0.1965"/>
      <inertia ixx="0.0001244" ixy="0" ixz="0" iyy="0.0001244" iyz="0" izz="3.93e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.02" length="0.08"/></geometry>
      <material name="hoap3_blue"/>
    </visual>
  </link>
  <!-- Elbow 0.111 below the shoulder (ARM_LINK2, assumed reading). -->
  <joint name="r_elbow" type="fixed">
    <parent link="r_upper_arm"/>
    <child link="r_forearm"/>
    <origin xyz="0 0 -0.111" rpy="0 0 0"/>
  </joint>
  <link name="r_forearm">
    <!-- mass p. 6-4; centre of mass and inertia (solid cylinder) assumed -->
    <inertial>
      <origin xyz="0 0 -0.105" rpy="0 0 0"/>
      <mass value="0.216"/>
      <inertia ixx="0.0002808" ixy="0" ixz="0" iyy="0.0002808" iyz="0" izz="4.32e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.105" rpy="0 0 0"/>
      <geometry><cylinder radius="0.02" length="0.12"/></geometry>
      <material name="hoap3_blue"/>
    </visual>
  </link>

  <!-- ===== Left leg: 1.4647 kg. Joint frames at the joint, axes x forward, y left, z up at zero. ===== -->
  <!-- Hip centre: y = +0.039 (p. 6-5); hip yaw, roll and pitch axes meet here. Limits [-31, 91] deg. -->
  <joint name="l_hip_yaw" type="revolute">
    <parent link="pelvis"/>
    <child link="l_hip_yaw_link"/>
    <origin xyz="0 0.039 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.5410520681182421" upper="1.5882496193148399" effort="3" velocity="5"/>
  </joint>
  <link name="l_hip_yaw_link">
    <!-- mass p. 6-4; centre of mass (0.020 above the hip centre) and inertia (solid box) assumed -->
    <inertial>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <mass value="0.0587"/>
      <inertia ixx="6.359e-06" ixy="0" ixz="0" iyy="9.783e-06" iyz="0" izz="1.223e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <geometry><cylinder radius="0.018" length="0.02"/></geometry>
      <material name="hoap3_dark"/>
    </visual>
  </link>
  <!-- Limits [-21, 31] deg. -->
  <joint name="l_hip_roll" type="revolute">
    <parent link="l_hip_yaw_link"/>
    <child link="l_hip_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.3665191429188092" upper="0.5410520681182421" effort="4.5" velocity="5"/>
  </joint>
  <link name="l_hip_roll_link">
    <!-- mass p. 6-4; centre of mass (at the hip centre) and inertia (solid box) assumed -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.21"/>
      <inertia ixx="5.6e-05" ixy="0" ixz="0" iyy="7.175e-05" iyz="0" izz="7.175e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.05 0.04 0.04"/></geometry>
      <material name="hoap3_dark"/>
    </visual>
  </link>
  <!-- Limits [-82, 71] deg; positive swings the thigh backward. -->
  <joint name="l_hip_pitch" type="revolute">
    <parent link="l_hip_roll_link"/>
    <child link="l_thigh"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.43116998663535" upper="1.239183768915974" effort="3" velocity="5"/>
  </joint>
  <link name="l_thigh">
    <!-- p. 6-4: 69.9 mm from the hip towards the knee, 6 mm sagittal offset (forward: assumed); DH diagonal (333, 714, 669) -> (izz, ixx, iyy), pitch 669 exact -->
    <inertial>
      <origin xyz="0.006 0 -0.0699" rpy="0 0 0"/>
      <mass value="0.519"/>
      <inertia ixx="0.000714" ixy="0" ixz="0" iyy="0.000669" iyz="0" izz="0.000333"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0525" rpy="0 0 0"/>
      <geometry><box size="0.05 0.06 0.105"/></geometry>
      <material name="hoap3_white"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0525" rpy="0 0 0"/>
      <geometry><box size="0.05 0.06 0.105"/></geometry>
    </collision>
  </link>
  <!-- Thigh 0.105 (p. 6-5). Limits [-1, 130] deg; positive bends the knee (foot moves backward). -->
  <joint name="l_knee" type="revolute">
    <parent link="l_thigh"/>
    <child link="l_shank"/>
    <origin xyz="0 0 -0.105" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.017453292519943295" upper="2.2689280275926285" effort="4.5" velocity="5"/>
  </joint>
  <link name="l_shank">
    <!-- p. 6-4: 50.8 mm below the knee, 5 mm sagittal offset (forward: assumed); DH diagonal (211, 332, 274) -> (izz, ixx, iyy), pitch 274 exact -->
    <inertial>
      <origin xyz="0.005 0 -0.0508" rpy="0 0 0"/>
      <mass value="0.328"/>
      <inertia ixx="0.000332" ixy="0" ixz="0" iyy="0.000274" iyz="0" izz="0.000211"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0525" rpy="0 0 0"/>
      <geometry><box size="0.05 0.06 0.105"/></geometry>
      <material name="hoap3_white"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0525" rpy="0 0 0"/>
      <geometry><box size="0.05 0.06 0.105"/></geometry>
    </collision>
  </link>
  <!-- Shank 0.105 (p. 6-5); ankle pitch and roll axes meet here. Limits [-61, 61] deg; positive lowers the toe. -->
  <joint name="l_ankle_pitch" type="revolute">
    <parent link="l_shank"/>
    <child link="l_ankle_link"/>
    <origin xyz="0 0 -0.105" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.064650843716541" upper="1.064650843716541" effort="4.5" velocity="5"/>
  </joint>
  <link name="l_ankle_link">
    <!-- mass p. 6-4; DH diagonal (64, 53, 53) -> (izz, ixx, iyy), pitch 53 exact; centre of mass: see header (foot split) -->
    <inertial>
      <origin xyz="0.005 0 0.0002" rpy="0 0 0"/>
      <mass value="0.195"/>
      <inertia ixx="5.3e-05" ixy="0" ixz="0" iyy="5.3e-05" iyz="0" izz="6.4e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.03 0.03 0.03"/></geometry>
      <material name="hoap3_dark"/>
    </visual>
  </link>
  <!-- Limits [-25, 25] deg; positive raises the foot's +y (left) edge. -->
  <joint name="l_ankle_roll" type="revolute">
    <parent link="l_ankle_link"/>
    <child link="l_foot"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.4363323129985824" upper="0.4363323129985824" effort="3" velocity="5"/>
  </joint>
  <link name="l_foot">
    <!-- mass p. 6-4; DH diagonal (219, 178, 82) -> (izz, iyy, ixx), pitch 178 exact; centre of mass: see header (foot split) -->
    <inertial>
      <origin xyz="0.005 0 -0.02949" rpy="0 0 0"/>
      <mass value="0.154"/>
      <inertia ixx="8.2e-05" ixy="0" ixz="0" iyy="0.000178" iyz="0" izz="0.000219"/>
    </inertial>
    <visual>
      <origin xyz="0.014 0.005 -0.035" rpy="0 0 0"/>
      <geometry><box size="0.108 0.073 0.01"/></geometry>
      <material name="hoap3_blue"/>
    </visual>
    <collision>
      <origin xyz="0.014 0.005 -0.035" rpy="0 0 0"/>
      <geometry><box size="0.108 0.073 0.01"/></geometry>
    </collision>
  </link>
  <!-- Sole plane 0.040 below the ankle axes (p. 6-5); sole frame axes as the pelvis at zero. -->
  <joint name="l_sole_joint" type="fixed">
    <parent link="l_foot"/>
    <child link="l_sole"/>
    <origin xyz="0 0 -0.04" rpy="0 0 0"/>
  </joint>
  <link name="l_sole"/>

  <!-- ===== Right leg: 1.4647 kg. Joint frames at the joint, axes x forward, y left, z up at zero. ===== -->
  <!-- Hip centre: y = -0.039 (p. 6-5); hip yaw, roll and pitch axes meet here. Limits [-91, 31] deg. -->
  <joint name="r_hip_yaw" type="revolute">
    <parent link="pelvis"/>
    <child link="r_hip_yaw_link"/>
    <origin xyz="0 -0.039 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5882496193148399" upper="0.5410520681182421" effort="3" velocity="5"/>
  </joint>
  <link name="r_hip_yaw_link">
    <!-- mass p. 6-4; centre of mass (0.020 above the hip centre) and inertia (solid box) assumed -->
    <inertial>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <mass value="0.0587"/>
      <inertia ixx="6.359e-06" ixy="0" ixz="0" iyy="9.783e-06" iyz="0" izz="1.223e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <geometry><cylinder radius="0.018" length="0.02"/></geometry>
      <material name="hoap3_dark"/>
    </visual>
  </link>
  <!-- Limits [-31, 21] deg. -->
  <joint name="r_hip_roll" type="revolute">
    <parent link="r_hip_yaw_link"/>
    <child link="r_hip_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.5410520681182421" upper="0.3665191429188092" effort="4.5" velocity="5"/>
  </joint>
  <link name="r_hip_roll_link">
    <!-- mass p. 6-4; centre of mass (at the hip centre) and inertia (solid box) assumed -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.21"/>
      <inertia ixx="5.6e-05" ixy="0" ixz="0" iyy="7.175e-05" iyz="0" izz="7.175e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.05 0.04 0.04"/></geometry>
      <material name="hoap3_dark"/>
    </visual>
  </link>
  <!-- Limits [-82, 71] deg; positive swings the thigh backward. -->
  <joint name="r_hip_pitch" type="revolute">
    <parent link="r_hip_roll_link"/>
    <child link="r_thigh"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.43116998663535" upper="1.239183768915974" effort="3" velocity="5"/>
  </joint>
  <link name="r_thigh">
    <!-- p. 6-4: 69.9 mm from the hip towards the knee, 6 mm sagittal offset (forward: assumed); DH diagonal (333, 714, 669) -> (izz, ixx, iyy), pitch 669 exact -->
    <inertial>
      <origin xyz="0.006 0 -0.0699" rpy="0 0 0"/>
      <mass value="0.519"/>
      <inertia ixx="0.000714" ixy="0" ixz="0" iyy="0.000669" iyz="0" izz="0.000333"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0525" rpy="0 0 0"/>
      <geometry><box size="0.05 0.06 0.105"/></geometry>
      <material name="hoap3_white"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0525" rpy="0 0 0"/>
      <geometry><box size="0.05 0.06 0.105"/></geometry>
    </collision>
  </link>
  <!-- Thigh 0.105 (p. 6-5). Limits [-1, 130] deg; positive bends the knee (foot moves backward). -->
  <joint name="r_knee" type="revolute">
    <parent link="r_thigh"/>
    <child link="r_shank"/>
    <origin xyz="0 0 -0.105" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.017453292519943295" upper="2.2689280275926285" effort="4.5" velocity="5"/>
  </joint>
  <link name="r_shank">
    <!-- p. 6-4: 50.8 mm below the knee, 5 mm sagittal offset (forward: assumed); DH diagonal (211, 332, 274) -> (izz, ixx, iyy), pitch 274 exact -->
    <inertial>
      <origin xyz="0.005 0 -0.0508" rpy="0 0 0"/>
      <mass value="0.328"/>
      <inertia ixx="0.000332" ixy="0" ixz="0" iyy="0.000274" iyz="0" izz="0.000211"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0525" rpy="0 0 0"/>
      <geometry><box size="0.05 0.06 0.105"/></geometry>
      <material name="hoap3_white"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0525" rpy="0 0 0"/>
      <geometry><box size="0.05 0.06 0.105"/></geometry>
    </collision>
  </link>
  <!-- Shank 0.105 (p. 6-5); ankle pitch and roll axes meet here. Limits [-61, 61] deg; positive lowers the toe. -->
  <joint name="r_ankle_pitch" type="revolute">
    <parent link="r_shank"/>
    <child link="r_ankle_link"/>
    <origin xyz="0 0 -0.105" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.064650843716541" upper="1.064650843716541" effort="4.5" velocity="5"/>
  </joint>
  <link name="r_ankle_link">
    <!-- mass p. 6-4; DH diagonal (64, 53, 53) -> (izz, ixx, iyy), pitch 53 exact; centre of mass: see header (foot split) -->
    <inertial>
      <origin xyz="0.005 0 0.0002" rpy="0 0 0"/>
      <mass value="0.195"/>
      <inertia ixx="5.3e-05" ixy="0" ixz="0" iyy="5.3e-05" iyz="0" izz="6.4e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.03 0.03 0.03"/></geometry>
      <material name="hoap3_dark"/>
    </visual>
  </link>
  <!-- Limits [-25, 25] deg; positive raises the foot's +y (left) edge. -->
  <joint name="r_ankle_roll" type="revolute">
    <parent link="r_ankle_link"/>
    <child link="r_foot"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.4363323129985824" upper="0.4363323129985824" effort="3" velocity="5"/>
  </joint>
  <link name="r_foot">
    <!-- mass p. 6-4; DH diagonal (219, 178, 82) -> (izz, iyy, ixx), pitch 178 exact; centre of mass: see header (foot split) -->
    <inertial>
      <origin xyz="0.005 0 -0.02949" rpy="0 0 0"/>
      <mass value="0.154"/>
      <inertia ixx="8.2e-05" ixy="0" ixz="0" iyy="0.000178" iyz="0" izz="0.000219"/>
    </inertial>
    <visual>
      <origin xyz="0.014 -0.005 -0.035" rpy="0 0 0"/>
      <geometry><box size="0.108 0.073 0.01"/></geometry>
      <material name="hoap3_blue"/>
    </visual>
    <collision>
      <origin xyz="0.014 -0.005 -0.035" rpy="0 0 0"/>
      <geometry><box size="0.108 0.073 0.01"/></geometry>
    </collision>
  </link>
  <!-- Sole plane 0.040 below the ankle axes (p. 6-5); sole frame axes as the pelvis at zero. -->
  <joint name="r_sole_joint" type="fixed">
    <parent link="r_foot"/>
    <child link="r_sole"/>
    <origin xyz="0 0 -0.04" rpy="0 0 0"/>
  </joint>
  <link name="r_sole"/>
</robot>
