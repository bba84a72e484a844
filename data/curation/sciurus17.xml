<curation robot="sciurus17" file="sciurus17.urdf" base="base_link">
  <note>waist_yaw torso; neck yaw/pitch. 7-DoF arms: 1-2 shoulder, 3 upper arm rotation, 4 elbow, 5 forearm, 6-7 wrist. Gripper (and its mimic) not curated.</note>
  <group name="torso"><joint name="waist_yaw_joint"/></group>
  <group name="neck"><joint name="neck_yaw_joint"/><joint name="neck_pitch_joint"/></group>
  <arm side="right" hand="r_link7">
    <group name="girdle"/>
    <group name="shoulder"><joint name="r_arm_joint1"/><joint name="r_arm_joint2"/></group>
    <group name="upper_arm"><joint name="r_arm_joint3"/></group>
    <group name="elbow"><joint name="r_arm_joint4"/></group>
    <group name="forearm"><joint name="r_arm_joint5"/></group>
    <group name="wrist"><joint name="r_arm_joint6"/><joint name="r_arm_joint7"/></group>
  </arm>
  <arm side="left" hand="l_link7">
    <group name="girdle"/>
    <group name="shoulder"><joint name="l_arm_joint1"/><joint name="l_arm_joint2"/></group>
    <group name="upper_arm"><joint name="l_arm_joint3"/></group>
    <group name="elbow"><joint name="l_arm_joint4"/></group>
    <group name="forearm"><joint name="l_arm_joint5"/></group>
    <group name="wrist"><joint name="l_arm_joint6"/><joint name="l_arm_joint7"/></group>
  </arm>
  <pose joint="l_arm_joint1" q="3.8825155258446653e-10"/>
  <pose joint="l_arm_joint2" q="1.1107442293678373"/>
  <pose joint="l_arm_joint3" q="-9.3507198094127931e-10"/>
  <pose joint="l_arm_joint4" q="-7.7250764418905281e-10"/>
  <pose joint="r_arm_joint1" q="-1.4681330956999203e-09"/>
  <pose joint="r_arm_joint2" q="-1.1115130026236717"/>
  <pose joint="r_arm_joint3" q="3.1223880079970475e-09"/>
  <pose joint="r_arm_joint4" q="3.3064637729108132e-09"/>
</curation>
