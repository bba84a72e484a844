<curation robot="tiago_dual" file="tiago_dual.xml" base="base_link">
  <note>Prismatic torso lift not curated (no revolute torso joint). head_1/2. 7-DoF arms: 1-2 shoulder, 3 upper arm rotation, 4 elbow, 5 forearm, 6-7 wrist. Gripper slides not curated.</note>
  <group name="torso"/>
  <group name="neck"><joint name="head_1_joint"/><joint name="head_2_joint"/></group>
  <arm side="right" hand="arm_right_7_link">
    <group name="girdle"/>
    <group name="shoulder"><joint name="arm_right_1_joint"/><joint name="arm_right_2_joint"/></group>
    <group name="upper_arm"><joint name="arm_right_3_joint"/></group>
    <group name="elbow"><joint name="arm_right_4_joint"/></group>
    <group name="forearm"><joint name="arm_right_5_joint"/></group>
    <group name="wrist"><joint name="arm_right_6_joint"/><joint name="arm_right_7_joint"/></group>
  </arm>
  <arm side="left" hand="arm_left_7_link">
    <group name="girdle"/>
    <group name="shoulder"><joint name="arm_left_1_joint"/><joint name="arm_left_2_joint"/></group>
    <group name="upper_arm"><joint name="arm_left_3_joint"/></group>
    <group name="elbow"><joint name="arm_left_4_joint"/></group>
    <group name="forearm"><joint name="arm_left_5_joint"/></group>
    <group name="wrist"><joint name="arm_left_6_joint"/><joint name="arm_left_7_joint"/></group>
  </arm>
  <pose joint="arm_left_1_joint" q="-0.058605417948347602"/>
  <pose joint="arm_left_2_joint" q="1.1124703120267507"/>
  <pose joint="arm_left_3_joint" q="1.6242286951846772"/>
  <pose joint="arm_left_4_joint" q="0.089868469368687878"/>
  <pose joint="arm_right_1_joint" q="-0.030192324271814681"/>
  <pose joint="arm_right_2_joint" q="1.1152092677639609"/>
  <pose joint="arm_right_3_joint" q="1.5708"/>
  <pose joint="arm_right_4_joint" q="0.068250327974884048"/>
</curation>
