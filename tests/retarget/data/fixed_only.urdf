<?xml version="1.0"?>
<robot name="fixed_only">
  <link name="base"/>
  <link name="palm"/>
  <joint name="weld" type="fixed">
    <parent link="base"/>
    <child link="palm"/>
    <origin xyz="0.3 0.2 0.3" rpy="0 0 0"/>
  </joint>
</robot>
