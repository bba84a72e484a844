<curation robot="x1" file="xyber_x1_flat.xml" base="x1-body">
  <note>lumbar yaw/roll/pitch torso; no neck. shoulder pitch/roll/yaw, elbow_pitch elbow, elbow_yaw turns about the forearm (forearm), wrist pitch/roll.</note>
  <group name="torso"><joint name="lumbar_yaw_joint"/><joint name="lumbar_roll_joint"/><joint name="lumbar_pitch_joint"/></group>
  <group name="neck"/>
  <arm side="right" hand="link_right_wrist_roll">
    <group name="girdle"/>
    <group name="shoulder"><joint name="right_shoulder_pitch_joint"/><joint name="right_shoulder_roll_joint"/><joint name="right_shoulder_yaw_joint"/></group>
    <group name="upper_arm"/>
    <group name="elbow"><joint name="right_elbow_pitch_joint"/></group>
    <group name="forearm"><joint name="right_elbow_yaw_joint"/></group>
    <group name="wrist"><joint name="right_wrist_pitch_joint"/><joint name="right_wrist_roll_joint"/></group>
  </arm>
  <arm side="left" hand="link_left_wrist_roll">
    <group name="girdle"/>
    <group name="shoulder"><joint name="left_shoulder_pitch_joint"/><joint name="left_shoulder_roll_joint"/><joint name="left_shoulder_yaw_joint"/></group>
    <group name="upper_arm"/>
    <group name="elbow"><joint name="left_elbow_pitch_joint"/></group>
    <group name="forearm"><joint name="left_elbow_yaw_joint"/></group>
    <group name="wrist"><joint name="left_wrist_pitch_joint"/><joint name="left_wrist_roll_joint"/></group>
  </arm>
  <pose joint="left_shoulder_pitch_joint" q="-3.0138690523127822"/>
  <pose joint="left_shoulder_roll_joint" q="-2.7083650984081551"/>
  <pose joint="left_shoulder_yaw_joint" q="-2.9129762270009056"/>
  <pose joint="left_elbow_pitch_joint" q="0.13787572885538349"/>
  <pose joint="right_shoulder_pitch_joint" q="-3.0705034632172969"/>
  <pose joint="right_shoulder_roll_joint" q="-2.6978601369269311"/>
  <pose joint="right_shoulder_yaw_joint" q="-3.0226116377514574"/>
  <pose joint="right_elbow_pitch_joint" q="0.058791732554747199"/>
</curation>
