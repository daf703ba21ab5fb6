<?xml version="1.0"?>
<robot name="malformed">
  <link name="base"/>
  <link name="tip">
  <joint name="j" type="revolute">
    <parent link="base"/>
    <child link="tip"/>
  </joint>
</robot>
