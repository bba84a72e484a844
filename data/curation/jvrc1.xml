<curation robot="jvrc1" file="jvrc1.xml" base="PELVIS_S">
  <note>WAIST_Y/P/R torso; NECK_Y/R/P. ELBOW_Y turns about the forearm: forearm group. Fingers not curated.</note>
  <group name="torso"><joint name="WAIST_Y"/><joint name="WAIST_P"/><joint name="WAIST_R"/></group>
  <group name="neck"><joint name="NECK_Y"/><joint name="NECK_R"/><joint name="NECK_P"/></group>
  <arm side="right" hand="R_WRIST_Y_S">
    <group name="girdle"/>
    <group name="shoulder"><joint name="R_SHOULDER_P"/><joint name="R_SHOULDER_R"/><joint name="R_SHOULDER_Y"/></group>
    <group name="upper_arm"/>
    <group name="elbow"><joint name="R_ELBOW_P"/></group>
    <group name="forearm"><joint name="R_ELBOW_Y"/></group>
    <group name="wrist"><joint name="R_WRIST_R"/><joint name="R_WRIST_Y"/></group>
  </arm>
  <arm side="left" hand="L_WRIST_Y_S">
    <group name="girdle"/>
    <group name="shoulder"><joint name="L_SHOULDER_P"/><joint name="L_SHOULDER_R"/><joint name="L_SHOULDER_Y"/></group>
    <group name="upper_arm"/>
    <group name="elbow"><joint name="L_ELBOW_P"/></group>
    <group name="forearm"><joint name="L_ELBOW_Y"/></group>
    <group name="wrist"><joint name="L_WRIST_R"/><joint name="L_WRIST_Y"/></group>
  </arm>
  <pose joint="L_SHOULDER_P" q="0.015142456144399494"/>
  <pose joint="L_SHOULDER_R" q="0.5235491315217653"/>
  <pose joint="L_SHOULDER_Y" q="0.0075710110490264807"/>
  <pose joint="L_ELBOW_P" q="-0.02984884152986228"/>
  <pose joint="R_SHOULDER_P" q="0.015142456151873023"/>
  <pose joint="R_SHOULDER_R" q="-0.52354913152148652"/>
  <pose joint="R_SHOULDER_Y" q="-0.0075710110705027008"/>
  <pose joint="R_ELBOW_P" q="-0.029848841546752301"/>
</curation>
