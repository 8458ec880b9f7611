<!-- Found by fuzzing (issue 17): a link 1e308 m away gave its body an infinite inertia and the
     generated constants NaN, an internal error; lengths are now limited (docs/LIMITS.md). -->
<robot name="r">
  <link name="a"/>
  <link name="b">
    <inertial>
      <origin xyz="1e308 0 0"/>
      <mass value="1"/>
      <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/>
    </inertial>
  </link>
  <joint name="j" type="revolute">
    <parent link="a"/>
    <child link="b"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
</robot>
