<curation robot="pr2" file="pr2.urdf" base="base_link">
  <note>Prismatic torso_lift_joint not curated; laser tilt not curated. shoulder pan/lift, upper_arm_roll, elbow_flex, forearm_roll, wrist flex/roll. Gripper joints not curated.</note>
  <group name="torso"/>
  <group name="neck"><joint name="head_pan_joint"/><joint name="head_tilt_joint"/></group>
  <arm side="right" hand="r_wrist_roll_link">
    <group name="girdle"/>
    <group name="shoulder"><joint name="r_shoulder_pan_joint"/><joint name="r_shoulder_lift_joint"/></group>
    <group name="upper_arm"><joint name="r_upper_arm_roll_joint"/></group>
    <group name="elbow"><joint name="r_elbow_flex_joint"/></group>
    <group name="forearm"><joint name="r_forearm_roll_joint"/></group>
    <group name="wrist"><joint name="r_wrist_flex_joint"/><joint name="r_wrist_roll_joint"/></group>
  </arm>
  <arm side="left" hand="l_wrist_roll_link">
    <group name="girdle"/>
    <group name="shoulder"><joint name="l_shoulder_pan_joint"/><joint name="l_shoulder_lift_joint"/></group>
    <group name="upper_arm"><joint name="l_upper_arm_roll_joint"/></group>
    <group name="elbow"><joint name="l_elbow_flex_joint"/></group>
    <group name="forearm"><joint name="l_forearm_roll_joint"/></group>
    <group name="wrist"><joint name="l_wrist_flex_joint"/><joint name="l_wrist_roll_joint"/></group>
  </arm>
  <pose joint="l_shoulder_pan_joint" q="1.5707963228230464"/>
  <pose joint="l_shoulder_lift_joint" q="1.1159619970802557"/>
  <pose joint="l_upper_arm_roll_joint" q="1.570796320257682"/>
  <pose joint="l_elbow_flex_joint" q="0"/>
  <pose joint="r_shoulder_pan_joint" q="-1.5707963221641839"/>
  <pose joint="r_shoulder_lift_joint" q="1.1166100894692474"/>
  <pose joint="r_upper_arm_roll_joint" q="-1.5707963205573217"/>
  <pose joint="r_elbow_flex_joint" q="0"/>
</curation>
