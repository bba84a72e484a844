<curation robot="g1" file="g1.xml" base="pelvis">
  <note>29-DoF G1: waist yaw/roll/pitch from the pelvis; no neck joint. shoulder_yaw sits halfway down the upper arm but is named and counted as shoulder (3 joints). Three wrist joints.</note>
  <group name="torso"><joint name="waist_yaw_joint"/><joint name="waist_roll_joint"/><joint name="waist_pitch_joint"/></group>
  <group name="neck"/>
  <arm side="right" hand="right_wrist_yaw_link">
    <group name="girdle"/>
    <group name="shoulder"><joint name="right_shoulder_pitch_joint"/><joint name="right_shoulder_roll_joint"/><joint name="right_shoulder_yaw_joint"/></group>
    <group name="upper_arm"/>
    <group name="elbow"><joint name="right_elbow_joint"/></group>
    <group name="forearm"/>
    <group name="wrist"><joint name="right_wrist_roll_joint"/><joint name="right_wrist_pitch_joint"/><joint name="right_wrist_yaw_joint"/></group>
  </arm>
  <arm side="left" hand="left_wrist_yaw_link">
    <group name="girdle"/>
    <group name="shoulder"><joint name="left_shoulder_pitch_joint"/><joint name="left_shoulder_roll_joint"/><joint name="left_shoulder_yaw_joint"/></group>
    <group name="upper_arm"/>
    <group name="elbow"><joint name="left_elbow_joint"/></group>
    <group name="forearm"/>
    <group name="wrist"><joint name="left_wrist_roll_joint"/><joint name="left_wrist_pitch_joint"/><joint name="left_wrist_yaw_joint"/></group>
  </arm>
  <pose joint="left_shoulder_pitch_joint" q="0.10448216917188963"/>
  <pose joint="left_shoulder_roll_joint" q="0.45503662237518377"/>
  <pose joint="left_shoulder_yaw_joint" q="0.021080091107970565"/>
  <pose joint="left_elbow_joint" q="1.3967084028519932"/>
  <pose joint="right_shoulder_pitch_joint" q="0.10412392274149267"/>
  <pose joint="right_shoulder_roll_joint" q="-0.4548384184514489"/>
  <pose joint="right_shoulder_yaw_joint" q="-0.020528260295889209"/>
  <pose joint="right_elbow_joint" q="1.3974510183053923"/>
</curation>
