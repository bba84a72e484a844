<curation robot="h1" file="h1.xml" base="pelvis">
  <note>Torso yaw from the pelvis; no neck. No wrist or hand body: hand point = centre of the hand collision sphere (0.28 0 -0.015 in the elbow link).</note>
  <group name="torso"><joint name="torso"/></group>
  <group name="neck"/>
  <arm side="right" hand="right_elbow_link" hand_point="0.28000000000000003 0 -0.014999999999999999">
    <group name="girdle"/>
    <group name="shoulder"><joint name="right_shoulder_pitch"/><joint name="right_shoulder_roll"/><joint name="right_shoulder_yaw"/></group>
    <group name="upper_arm"/>
    <group name="elbow"><joint name="right_elbow"/></group>
    <group name="forearm"/>
    <group name="wrist"/>
  </arm>
  <arm side="left" hand="left_elbow_link" hand_point="0.28000000000000003 0 -0.014999999999999999">
    <group name="girdle"/>
    <group name="shoulder"><joint name="left_shoulder_pitch"/><joint name="left_shoulder_roll"/><joint name="left_shoulder_yaw"/></group>
    <group name="upper_arm"/>
    <group name="elbow"><joint name="left_elbow"/></group>
    <group name="forearm"/>
    <group name="wrist"/>
  </arm>
  <pose joint="left_shoulder_pitch" q="0.056652133937270352"/>
  <pose joint="left_shoulder_roll" q="0.48522768528547128"/>
  <pose joint="left_shoulder_yaw" q="0.002618235914373059"/>
  <pose joint="left_elbow" q="1.4609337628992252"/>
  <pose joint="right_shoulder_pitch" q="0.05698542137485052"/>
  <pose joint="right_shoulder_roll" q="-0.48503294078389858"/>
  <pose joint="right_shoulder_yaw" q="-0.0027879893935424077"/>
  <pose joint="right_elbow" q="1.4602494723938797"/>
</curation>
