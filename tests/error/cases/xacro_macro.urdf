<?xml version="1.0"?>
<!-- A xacro file given where a URDF is expected: safegen must say to expand it first. -->
<robot name="leg" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="length" value="0.3"/>
  <xacro:macro name="segment" params="name">
    <link name="${name}_link"/>
  </xacro:macro>
  <link name="base_link"/>
  <xacro:segment name="foot"/>
</robot>
