<curation robot="icub" file="model.urdf" base="root_link" rotation="0 0 3.1415926535897931">
  <note>iCub root_link has x backward, y right: rotation yaw = pi gives the canonical frame. l_wrist_prosup is the forearm pronation/supination; wrist pitch/yaw. Torso pitch/roll/yaw, neck pitch/roll/yaw.</note>
  <group name="torso"><joint name="torso_pitch"/><joint name="torso_roll"/><joint name="torso_yaw"/></group>
  <group name="neck"><joint name="neck_pitch"/><joint name="neck_roll"/><joint name="neck_yaw"/></group>
  <arm side="right" hand="r_hand">
    <group name="girdle"/>
    <group name="shoulder"><joint name="r_shoulder_pitch"/><joint name="r_shoulder_roll"/><joint name="r_shoulder_yaw"/></group>
    <group name="upper_arm"/>
    <group name="elbow"><joint name="r_elbow"/></group>
    <group name="forearm"><joint name="r_wrist_prosup"/></group>
    <group name="wrist"><joint name="r_wrist_pitch"/><joint name="r_wrist_yaw"/></group>
  </arm>
  <arm side="left" hand="l_hand">
    <group name="girdle"/>
    <group name="shoulder"><joint name="l_shoulder_pitch"/><joint name="l_shoulder_roll"/><joint name="l_shoulder_yaw"/></group>
    <group name="upper_arm"/>
    <group name="elbow"><joint name="l_elbow"/></group>
    <group name="forearm"><joint name="l_wrist_prosup"/></group>
    <group name="wrist"><joint name="l_wrist_pitch"/><joint name="l_wrist_yaw"/></group>
  </arm>
  <pose joint="l_shoulder_pitch" q="0.17453292519943295"/>
  <pose joint="l_shoulder_roll" q="0.57474454998932267"/>
  <pose joint="l_shoulder_yaw" q="0.074871404860907945"/>
  <pose joint="l_elbow" q="0.26179938779914941"/>
  <pose joint="r_shoulder_pitch" q="0.17453292519943295"/>
  <pose joint="r_shoulder_roll" q="0.534765541069393"/>
  <pose joint="r_shoulder_yaw" q="-0.087287904925347465"/>
  <pose joint="r_elbow" q="0.26179938779914941"/>
</curation>
