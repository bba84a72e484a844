<curation robot="apollo" file="apptronik_apollo.xml" base="base_link">
  <note>Torso yaw/roll/pitch from base_link (pelvis); neck yaw/roll/pitch. Shoulder aa/ie/fe are the three primary shoulder joints (ie = humeral rotation, but at the shoulder, so shoulder group).</note>
  <group name="torso"><joint name="torso_yaw"/><joint name="torso_roll"/><joint name="torso_pitch"/></group>
  <group name="neck"><joint name="neck_yaw"/><joint name="neck_roll"/><joint name="neck_pitch"/></group>
  <arm side="right" hand="r_wrist_pitch_link">
    <group name="girdle"/>
    <group name="shoulder"><joint name="r_shoulder_aa"/><joint name="r_shoulder_ie"/><joint name="r_shoulder_fe"/></group>
    <group name="upper_arm"/>
    <group name="elbow"><joint name="r_elbow_fe"/></group>
    <group name="forearm"/>
    <group name="wrist"><joint name="r_wrist_roll"/><joint name="r_wrist_yaw"/><joint name="r_wrist_pitch"/></group>
  </arm>
  <arm side="left" hand="l_wrist_pitch_link">
    <group name="girdle"/>
    <group name="shoulder"><joint name="l_shoulder_aa"/><joint name="l_shoulder_ie"/><joint name="l_shoulder_fe"/></group>
    <group name="upper_arm"/>
    <group name="elbow"><joint name="l_elbow_fe"/></group>
    <group name="forearm"/>
    <group name="wrist"><joint name="l_wrist_roll"/><joint name="l_wrist_yaw"/><joint name="l_wrist_pitch"/></group>
  </arm>
  <pose joint="l_shoulder_aa" q="0.44334111408028731"/>
  <pose joint="l_shoulder_ie" q="0.26179896331394997"/>
  <pose joint="l_shoulder_fe" q="0.079199158396145872"/>
  <pose joint="l_elbow_fe" q="-0.28321747775625195"/>
  <pose joint="r_shoulder_aa" q="-0.44413277788334804"/>
  <pose joint="r_shoulder_ie" q="-0.26179896409494063"/>
  <pose joint="r_shoulder_fe" q="0.07919916591252521"/>
  <pose joint="r_elbow_fe" q="-0.28321749969834392"/>
</curation>
