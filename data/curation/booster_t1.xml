<curation robot="booster_t1" file="t1.xml" base="Trunk">
  <note>The arms are T-posed in the file: Left_Elbow_Pitch turns about the upper arm (humeral rotation, upper_arm) and Left_Elbow_Yaw is the actual elbow flexion. Waist is a leg-side yaw below the trunk, not curated (the upper body starts at Trunk). No wrist joint: hand point = centre of the hand collision cylinder (0 +-0.13 0 in left/right_hand_link).</note>
  <group name="torso"/>
  <group name="neck"><joint name="AAHead_yaw"/><joint name="Head_pitch"/></group>
  <arm side="right" hand="right_hand_link" hand_point="0 -0.13 0">
    <group name="girdle"/>
    <group name="shoulder"><joint name="Right_Shoulder_Pitch"/><joint name="Right_Shoulder_Roll"/></group>
    <group name="upper_arm"><joint name="Right_Elbow_Pitch"/></group>
    <group name="elbow"><joint name="Right_Elbow_Yaw"/></group>
    <group name="forearm"/>
    <group name="wrist"/>
  </arm>
  <arm side="left" hand="left_hand_link" hand_point="0 0.13 0">
    <group name="girdle"/>
    <group name="shoulder"><joint name="Left_Shoulder_Pitch"/><joint name="Left_Shoulder_Roll"/></group>
    <group name="upper_arm"><joint name="Left_Elbow_Pitch"/></group>
    <group name="elbow"><joint name="Left_Elbow_Yaw"/></group>
    <group name="forearm"/>
    <group name="wrist"/>
  </arm>
  <pose joint="Left_Shoulder_Pitch" q="0.00052445463675375892"/>
  <pose joint="Left_Shoulder_Roll" q="-1.1110341633795688"/>
  <pose joint="Left_Elbow_Pitch" q="-0.00080883894443411304"/>
  <pose joint="Left_Elbow_Yaw" q="-0.0013461362298671461"/>
  <pose joint="Right_Shoulder_Pitch" q="0.00045043712452394745"/>
  <pose joint="Right_Shoulder_Roll" q="1.1152096105904312"/>
  <pose joint="Right_Elbow_Pitch" q="-0.00069184754979144608"/>
  <pose joint="Right_Elbow_Yaw" q="0.0011848378615268529"/>
</curation>
