<curation robot="hrp4" file="hrp4.urdf" base="base_link">
  <note>CHEST_P, CHEST_Y torso; NECK_Y, NECK_P; 3 shoulder, elbow, 3 wrist. HAND_J0/J1 (fingers) not curated.</note>
  <group name="torso"><joint name="CHEST_P"/><joint name="CHEST_Y"/></group>
  <group name="neck"><joint name="NECK_Y"/><joint name="NECK_P"/></group>
  <arm side="right" hand="r_wrist">
    <group name="girdle"/>
    <group name="shoulder"><joint name="R_SHOULDER_P"/><joint name="R_SHOULDER_R"/><joint name="R_SHOULDER_Y"/></group>
    <group name="upper_arm"/>
    <group name="elbow"><joint name="R_ELBOW_P"/></group>
    <group name="forearm"/>
    <group name="wrist"><joint name="R_WRIST_Y"/><joint name="R_WRIST_P"/><joint name="R_WRIST_R"/></group>
  </arm>
  <arm side="left" hand="l_wrist">
    <group name="girdle"/>
    <group name="shoulder"><joint name="L_SHOULDER_P"/><joint name="L_SHOULDER_R"/><joint name="L_SHOULDER_Y"/></group>
    <group name="upper_arm"/>
    <group name="elbow"><joint name="L_ELBOW_P"/></group>
    <group name="forearm"/>
    <group name="wrist"><joint name="L_WRIST_Y"/><joint name="L_WRIST_P"/><joint name="L_WRIST_R"/></group>
  </arm>
  <pose joint="L_SHOULDER_P" q="0"/>
  <pose joint="L_SHOULDER_R" q="0.52359877489877626"/>
  <pose joint="L_SHOULDER_Y" q="0"/>
  <pose joint="L_ELBOW_P" q="0"/>
  <pose joint="R_SHOULDER_P" q="0"/>
  <pose joint="R_SHOULDER_R" q="-0.52359877489877626"/>
  <pose joint="R_SHOULDER_Y" q="0"/>
  <pose joint="R_ELBOW_P" q="0"/>
</curation>
