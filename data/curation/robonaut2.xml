<curation robot="robonaut2" file="r2c6.urdf" base="r2/robot_base">
  <note>r2c6 upper body. waist joint0 torso; neck joint0-2. arm joint0-1 shoulder, joint2 upper-arm roll, joint3 elbow, joint4 forearm roll, wrist pitch/yaw. Finger joints not curated.</note>
  <group name="torso"><joint name="r2/waist/joint0"/></group>
  <group name="neck"><joint name="r2/neck/joint0"/><joint name="r2/neck/joint1"/><joint name="r2/neck/joint2"/></group>
  <arm side="right" hand="r2/right_wrist_yaw">
    <group name="girdle"/>
    <group name="shoulder"><joint name="r2/right_arm/joint0"/><joint name="r2/right_arm/joint1"/></group>
    <group name="upper_arm"><joint name="r2/right_arm/joint2"/></group>
    <group name="elbow"><joint name="r2/right_arm/joint3"/></group>
    <group name="forearm"><joint name="r2/right_arm/joint4"/></group>
    <group name="wrist"><joint name="r2/right_arm/wrist/pitch"/><joint name="r2/right_arm/wrist/yaw"/></group>
  </arm>
  <arm side="left" hand="r2/left_wrist_yaw">
    <group name="girdle"/>
    <group name="shoulder"><joint name="r2/left_arm/joint0"/><joint name="r2/left_arm/joint1"/></group>
    <group name="upper_arm"><joint name="r2/left_arm/joint2"/></group>
    <group name="elbow"><joint name="r2/left_arm/joint3"/></group>
    <group name="forearm"><joint name="r2/left_arm/joint4"/></group>
    <group name="wrist"><joint name="r2/left_arm/wrist/pitch"/><joint name="r2/left_arm/wrist/yaw"/></group>
  </arm>
  <pose joint="r2/left_arm/joint0" q="0.39729591068706172"/>
  <pose joint="r2/left_arm/joint1" q="-1.2647193427666916"/>
  <pose joint="r2/left_arm/joint2" q="-1.9670978101877565"/>
  <pose joint="r2/left_arm/joint3" q="-0.42986484223344529"/>
  <pose joint="r2/right_arm/joint0" q="-0.39716786309896412"/>
  <pose joint="r2/right_arm/joint1" q="-1.2671637898641506"/>
  <pose joint="r2/right_arm/joint2" q="1.9689649737229222"/>
  <pose joint="r2/right_arm/joint3" q="-0.43149459116945149"/>
</curation>
