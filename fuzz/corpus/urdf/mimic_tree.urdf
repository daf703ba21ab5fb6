<?xml version="1.0"?>
<robot name="mimic_tree">
  <link name="base"/>
  <link name="arm"/>
  <link name="left"/>
  <link name="right"/>
  <link name="tool"/>
  <joint name="shoulder" type="revolute">
    <parent link="base"/>
    <child link="arm"/>
    <origin xyz="0 0 0.3" rpy="0 0.5 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" velocity="2" effort="10"/>
  </joint>
  <joint name="finger_l" type="prismatic">
    <parent link="arm"/>
    <child link="left"/>
    <origin xyz="0.2 0.05 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.04" velocity="0.1" effort="5"/>
  </joint>
  <joint name="finger_r" type="prismatic">
    <parent link="arm"/>
    <child link="right"/>
    <origin xyz="0.2 -0.05 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.04" velocity="0.1" effort="5"/>
    <mimic joint="finger_l" multiplier="1" offset="0"/>
  </joint>
  <joint name="wrist" type="continuous">
    <parent link="arm"/>
    <child link="tool"/>
    <origin xyz="0.25 0 0" rpy="1.5707963 0 0"/>
    <axis xyz="1 1 0"/>
  </joint>
</robot>
