<curation robot="rby1" file="model.xml" base="base">
  <note>Wheeled base; 6-DoF torso torso_0..5; head_0-1 neck. 7-DoF arms: 0-2 shoulder, 3 elbow, 4 forearm, 5-6 wrist. Gripper slides not curated.</note>
  <group name="torso"><joint name="torso_0"/><joint name="torso_1"/><joint name="torso_2"/><joint name="torso_3"/><joint name="torso_4"/><joint name="torso_5"/></group>
  <group name="neck"><joint name="head_0"/><joint name="head_1"/></group>
  <arm side="right" hand="EE_BODY_R">
    <group name="girdle"/>
    <group name="shoulder"><joint name="right_arm_0"/><joint name="right_arm_1"/><joint name="right_arm_2"/></group>
    <group name="upper_arm"/>
    <group name="elbow"><joint name="right_arm_3"/></group>
    <group name="forearm"><joint name="right_arm_4"/></group>
    <group name="wrist"><joint name="right_arm_5"/><joint name="right_arm_6"/></group>
  </arm>
  <arm side="left" hand="EE_BODY_L">
    <group name="girdle"/>
    <group name="shoulder"><joint name="left_arm_0"/><joint name="left_arm_1"/><joint name="left_arm_2"/></group>
    <group name="upper_arm"/>
    <group name="elbow"><joint name="left_arm_3"/></group>
    <group name="forearm"><joint name="left_arm_4"/></group>
    <group name="wrist"><joint name="left_arm_5"/><joint name="left_arm_6"/></group>
  </arm>
  <pose joint="left_arm_0" q="0.11356085086867126"/>
  <pose joint="left_arm_1" q="0.52249706632714721"/>
  <pose joint="left_arm_2" q="0.019678577300540737"/>
  <pose joint="left_arm_3" q="-0.23235707312714221"/>
  <pose joint="right_arm_0" q="0.11356085089596292"/>
  <pose joint="right_arm_1" q="-0.52249706631174275"/>
  <pose joint="right_arm_2" q="-0.019678577437787895"/>
  <pose joint="right_arm_3" q="-0.23235707319113538"/>
</curation>
