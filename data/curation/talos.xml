<curation robot="talos" file="talos.xml" base="base_link">
  <note>torso_1/2; head_1/2. 7-DoF arms: 1-2 shoulder, 3 upper arm rotation (down the arm), 4 elbow, 5 forearm rotation, 6-7 wrist. Gripper joints not curated.</note>
  <group name="torso"><joint name="torso_1_joint"/><joint name="torso_2_joint"/></group>
  <group name="neck"><joint name="head_1_joint"/><joint name="head_2_joint"/></group>
  <arm side="right" hand="arm_right_7_link">
    <group name="girdle"/>
    <group name="shoulder"><joint name="arm_right_1_joint"/><joint name="arm_right_2_joint"/></group>
    <group name="upper_arm"><joint name="arm_right_3_joint"/></group>
    <group name="elbow"><joint name="arm_right_4_joint"/></group>
    <group name="forearm"><joint name="arm_right_5_joint"/></group>
    <group name="wrist"><joint name="arm_right_6_joint"/><joint name="arm_right_7_joint"/></group>
  </arm>
  <arm side="left" hand="arm_left_7_link">
    <group name="girdle"/>
    <group name="shoulder"><joint name="arm_left_1_joint"/><joint name="arm_left_2_joint"/></group>
    <group name="upper_arm"><joint name="arm_left_3_joint"/></group>
    <group name="elbow"><joint name="arm_left_4_joint"/></group>
    <group name="forearm"><joint name="arm_left_5_joint"/></group>
    <group name="wrist"><joint name="arm_left_6_joint"/><joint name="arm_left_7_joint"/></group>
  </arm>
  <pose joint="arm_left_1_joint" q="0.1342898328653942"/>
  <pose joint="arm_left_2_joint" q="0.37709078283576808"/>
  <pose joint="arm_left_3_joint" q="-0.12973195459480333"/>
  <pose joint="arm_left_4_joint" q="-0.12627065367899529"/>
  <pose joint="arm_right_1_joint" q="-0.14075290742612062"/>
  <pose joint="arm_right_2_joint" q="-0.37464920562794102"/>
  <pose joint="arm_right_3_joint" q="0.1423236738758436"/>
  <pose joint="arm_right_4_joint" q="-0.13174673355329278"/>
</curation>
