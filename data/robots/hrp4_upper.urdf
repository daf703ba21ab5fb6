<?xml version="1.0"?>
<!--
  hrp4_upper: an HRP-4-like humanoid upper body for predik's retargeting
  experiments (paper Sec. IV-C). Kinematics only: no meshes, no inertias.
  Written for predik; not an official model of HRP-4 (AIST / Kawada).

  Structure, as on HRP-4 (Kaneko et al., "Humanoid robot HRP-4 - humanoid
  robotics platform with lightweight and slim body", IROS 2011: 34 DoF in all,
  7 DoF per arm, a 2-DoF chest (pitch, yaw), 151 cm, 39 kg):
    BODY (waist, the base frame; x forward, y left, z up)
      CHEST_P (pitch) - CHEST_Y (yaw)
        {R,L}_SHOULDER_P - _SHOULDER_R - _SHOULDER_Y - _ELBOW_P
          - _WRIST_Y - _WRIST_P - _WRIST_R - (fixed) r_hand / l_hand
        (fixed) head
  16 revolute joints. The legs, the fingers and the 2-DoF neck are left out
  (the neck is a fixed joint here: it moves no hand and would only add free
  coordinates to the IK).

  Sources of the figures:
  [K11] Kaneko et al., IROS 2011 (above): joint structure and overall size.
        Its tables of link lengths and joint ranges were not available to me,
        so the numbers below come from [C] and are marked as such.
  [C]   The public URDF of HRP-4C, the robot whose "high-density implementation"
        [K11] says HRP-4 reuses: github.com/isri-aist/hrp4c_description,
        urdf/HRP4Cmain.urdf (joint origins, position and velocity limits).
        HRP-4C is 158 cm tall, HRP-4 151 cm: HRP-4's arm segments are likely a
        few percent shorter than these; I keep HRP-4C's values unscaled
        (estimate: no published HRP-4 segment lengths found).
  [E]   Estimate by me, with the reason given in place.
  No acceleration limits: none are published; the retargeting driver then
  uses none (or the value given on its command line).
-->
<robot name="hrp4_upper">

  <link name="BODY"/>

  <!-- Chest. Origin from the waist: [C] CHEST_P (0.01 0 0.197). HRP-4C has a
       chest roll between pitch and yaw at the same point; HRP-4 has none [K11]. -->
  <joint name="CHEST_P" type="revolute">
    <parent link="BODY"/>
    <child link="CHEST_P_LINK"/>
    <origin xyz="0.01 0 0.197" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <!-- [C]: -12 .. +30 deg, 5.42 rad/s -->
    <limit lower="-0.20944" upper="0.523599" velocity="5.41837" effort="100"/>
  </joint>
  <link name="CHEST_P_LINK"/>

  <joint name="CHEST_Y" type="revolute">
    <parent link="CHEST_P_LINK"/>
    <child link="CHEST_Y_LINK"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <!-- [C]: +-35 deg, 5.82 rad/s -->
    <limit lower="-0.610865" upper="0.610865" velocity="5.81572" effort="100"/>
  </joint>
  <link name="CHEST_Y_LINK"/>

  <!-- Head: a fixed link at the neck origin [C] NECK_Y (-0.04 0 0.434), for the
       stick figures only. -->
  <joint name="NECK_FIXED" type="fixed">
    <parent link="CHEST_Y_LINK"/>
    <child link="head"/>
    <origin xyz="-0.04 0 0.434" rpy="0 0 0"/>
  </joint>
  <link name="head"/>

  <!-- ===================== right arm ===================== -->
  <!-- Shoulder origin [C] (-0.04 -0.16 0.285) from the chest. -->
  <joint name="R_SHOULDER_P" type="revolute">
    <parent link="CHEST_Y_LINK"/>
    <child link="R_SHOULDER_P_LINK"/>
    <origin xyz="-0.04 -0.16 0.285" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <!-- [C]: -147 .. +60 deg, 2.91 rad/s -->
    <limit lower="-2.56563" upper="1.0472" velocity="2.90786" effort="100"/>
  </joint>
  <link name="R_SHOULDER_P_LINK"/>

  <joint name="R_SHOULDER_R" type="revolute">
    <parent link="R_SHOULDER_P_LINK"/>
    <child link="R_SHOULDER_R_LINK"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <!-- [C]: -89 .. +10 deg (right arm: negative = away from the body), 2.51 rad/s -->
    <limit lower="-1.55334" upper="0.174533" velocity="2.50925" effort="100"/>
  </joint>
  <link name="R_SHOULDER_R_LINK"/>

  <joint name="R_SHOULDER_Y" type="revolute">
    <parent link="R_SHOULDER_R_LINK"/>
    <child link="R_SHOULDER_Y_LINK"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <!-- [C]: +-92 deg, 5.05 rad/s -->
    <limit lower="-1.6057" upper="1.6057" velocity="5.04791" effort="100"/>
  </joint>
  <link name="R_SHOULDER_Y_LINK"/>

  <!-- Upper arm 0.283 m [C]. -->
  <joint name="R_ELBOW_P" type="revolute">
    <parent link="R_SHOULDER_Y_LINK"/>
    <child link="R_ELBOW_P_LINK"/>
    <origin xyz="0 0 -0.283" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <!-- [C]: -123 .. +2 deg, 2.09 rad/s -->
    <limit lower="-2.14675" upper="0.0349066" velocity="2.09104" effort="100"/>
  </joint>
  <link name="R_ELBOW_P_LINK"/>

  <!-- Forearm rotation at the elbow, with HRP-4C's 10 deg carrying angle [C]
       (rpy -0.174533 0 0 on the right arm). -->
  <joint name="R_WRIST_Y" type="revolute">
    <parent link="R_ELBOW_P_LINK"/>
    <child link="R_WRIST_Y_LINK"/>
    <origin xyz="0 0 0" rpy="-0.174533 0 0"/>
    <axis xyz="0 0 1"/>
    <!-- [C]: +-92 deg, 3.80 rad/s -->
    <limit lower="-1.6057" upper="1.6057" velocity="3.80007" effort="100"/>
  </joint>
  <link name="R_WRIST_Y_LINK"/>

  <!-- Forearm 0.222445 m [C]. HRP-4 adds a wrist pitch that HRP-4C lacks
       [K11]; its range and speed are [E]: +-70 deg (a human wrist flexes about
       70-80 deg) and HRP-4C's wrist-roll speed. -->
  <joint name="R_WRIST_P" type="revolute">
    <parent link="R_WRIST_Y_LINK"/>
    <child link="R_WRIST_P_LINK"/>
    <origin xyz="0 0 -0.222445" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.22173" upper="1.22173" velocity="3.80007" effort="100"/>
  </joint>
  <link name="R_WRIST_P_LINK"/>

  <joint name="R_WRIST_R" type="revolute">
    <parent link="R_WRIST_P_LINK"/>
    <child link="R_WRIST_R_LINK"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <!-- [C]: +-84 deg, 3.80 rad/s -->
    <limit lower="-1.46608" upper="1.46608" velocity="3.80007" effort="100"/>
  </joint>
  <link name="R_WRIST_R_LINK"/>

  <!-- Hand frame: the grip point, 0.07 m beyond the wrist along the hand [E]:
       between HRP-4C's thumb joint (0.0526) and finger joint (0.0959) [C].
       Same orientation as the wrist-roll link (z from the grip towards the
       wrist). -->
  <joint name="r_hand_joint" type="fixed">
    <parent link="R_WRIST_R_LINK"/>
    <child link="r_hand"/>
    <origin xyz="0 0 -0.07" rpy="0 0 0"/>
  </joint>
  <link name="r_hand"/>

  <!-- ===================== left arm (mirror of the right) ===================== -->
  <joint name="L_SHOULDER_P" type="revolute">
    <parent link="CHEST_Y_LINK"/>
    <child link="L_SHOULDER_P_LINK"/>
    <origin xyz="-0.04 0.16 0.285" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <!-- [C] -->
    <limit lower="-2.56563" upper="1.0472" velocity="2.90786" effort="100"/>
  </joint>
  <link name="L_SHOULDER_P_LINK"/>

  <joint name="L_SHOULDER_R" type="revolute">
    <parent link="L_SHOULDER_P_LINK"/>
    <child link="L_SHOULDER_R_LINK"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <!-- [C]: -10 .. +89 deg (left arm: positive = away from the body) -->
    <limit lower="-0.174533" upper="1.55334" velocity="2.50925" effort="100"/>
  </joint>
  <link name="L_SHOULDER_R_LINK"/>

  <joint name="L_SHOULDER_Y" type="revolute">
    <parent link="L_SHOULDER_R_LINK"/>
    <child link="L_SHOULDER_Y_LINK"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <!-- [C] -->
    <limit lower="-1.6057" upper="1.6057" velocity="5.04791" effort="100"/>
  </joint>
  <link name="L_SHOULDER_Y_LINK"/>

  <joint name="L_ELBOW_P" type="revolute">
    <parent link="L_SHOULDER_Y_LINK"/>
    <child link="L_ELBOW_P_LINK"/>
    <origin xyz="0 0 -0.283" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <!-- [C] -->
    <limit lower="-2.14675" upper="0.0349066" velocity="2.09104" effort="100"/>
  </joint>
  <link name="L_ELBOW_P_LINK"/>

  <joint name="L_WRIST_Y" type="revolute">
    <parent link="L_ELBOW_P_LINK"/>
    <child link="L_WRIST_Y_LINK"/>
    <origin xyz="0 0 0" rpy="0.174533 0 0"/>
    <axis xyz="0 0 1"/>
    <!-- [C] -->
    <limit lower="-1.6057" upper="1.6057" velocity="3.80007" effort="100"/>
  </joint>
  <link name="L_WRIST_Y_LINK"/>

  <joint name="L_WRIST_P" type="revolute">
    <parent link="L_WRIST_Y_LINK"/>
    <child link="L_WRIST_P_LINK"/>
    <origin xyz="0 0 -0.222445" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <!-- [E], as R_WRIST_P -->
    <limit lower="-1.22173" upper="1.22173" velocity="3.80007" effort="100"/>
  </joint>
  <link name="L_WRIST_P_LINK"/>

  <joint name="L_WRIST_R" type="revolute">
    <parent link="L_WRIST_P_LINK"/>
    <child link="L_WRIST_R_LINK"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <!-- [C] -->
    <limit lower="-1.46608" upper="1.46608" velocity="3.80007" effort="100"/>
  </joint>
  <link name="L_WRIST_R_LINK"/>

  <joint name="l_hand_joint" type="fixed">
    <parent link="L_WRIST_R_LINK"/>
    <child link="l_hand"/>
    <origin xyz="0 0 -0.07" rpy="0 0 0"/>
  </joint>
  <link name="l_hand"/>

</robot>
