<curation robot="ergocub" file="model.urdf" base="root_link">
  <note>Standard iCub-family naming; l_wrist_yaw/roll/pitch are the wrist (the forearm pronation is l_wrist_yaw by geometry but named wrist: kept in wrist). Pinkie/finger joints not curated.</note>
  <group name="torso"><joint name="torso_roll"/><joint name="torso_pitch"/><joint name="torso_yaw"/></group>
  <group name="neck"><joint name="neck_pitch"/><joint name="neck_roll"/><joint name="neck_yaw"/></group>
  <arm side="right" hand="r_hand_palm">
    <group name="girdle"/>
    <group name="shoulder"><joint name="r_shoulder_pitch"/><joint name="r_shoulder_roll"/><joint name="r_shoulder_yaw"/></group>
    <group name="upper_arm"/>
    <group name="elbow"><joint name="r_elbow"/></group>
    <group name="forearm"/>
    <group name="wrist"><joint name="r_wrist_yaw"/><joint name="r_wrist_roll"/><joint name="r_wrist_pitch"/></group>
  </arm>
  <arm side="left" hand="l_hand_palm">
    <group name="girdle"/>
    <group name="shoulder"><joint name="l_shoulder_pitch"/><joint name="l_shoulder_roll"/><joint name="l_shoulder_yaw"/></group>
    <group name="upper_arm"/>
    <group name="elbow"><joint name="l_elbow"/></group>
    <group name="forearm"/>
    <group name="wrist"><joint name="l_wrist_yaw"/><joint name="l_wrist_roll"/><joint name="l_wrist_pitch"/></group>
  </arm>
  <pose joint="l_shoulder_pitch" q="0.25739182068078986"/>
  <pose joint="l_shoulder_roll" q="0.1361508929494176"/>
  <pose joint="l_shoulder_yaw" q="-0.28225139335554417"/>
  <pose joint="l_elbow" q="0.17582580742450091"/>
  <pose joint="r_shoulder_pitch" q="0.24963902685884293"/>
  <pose joint="r_shoulder_roll" q="0.13649793329352408"/>
  <pose joint="r_shoulder_yaw" q="-0.27963061051344229"/>
  <pose joint="r_elbow" q="0.16570069625991324"/>
</curation>
