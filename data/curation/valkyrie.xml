<curation robot="valkyrie" file="valkyrie_sim.urdf" base="pelvis">
  <note>torsoYaw/Pitch/Roll; lowerNeckPitch, neckYaw, upperNeckPitch; 3 shoulder, elbow, ForearmYaw forearm, WristRoll/Pitch wrist. hokuyo (sensor) and fingers not curated.</note>
  <group name="torso"><joint name="torsoYaw"/><joint name="torsoPitch"/><joint name="torsoRoll"/></group>
  <group name="neck"><joint name="lowerNeckPitch"/><joint name="neckYaw"/><joint name="upperNeckPitch"/></group>
  <arm side="right" hand="rightPalm">
    <group name="girdle"/>
    <group name="shoulder"><joint name="rightShoulderPitch"/><joint name="rightShoulderRoll"/><joint name="rightShoulderYaw"/></group>
    <group name="upper_arm"/>
    <group name="elbow"><joint name="rightElbowPitch"/></group>
    <group name="forearm"><joint name="rightForearmYaw"/></group>
    <group name="wrist"><joint name="rightWristRoll"/><joint name="rightWristPitch"/></group>
  </arm>
  <arm side="left" hand="leftPalm">
    <group name="girdle"/>
    <group name="shoulder"><joint name="leftShoulderPitch"/><joint name="leftShoulderRoll"/><joint name="leftShoulderYaw"/></group>
    <group name="upper_arm"/>
    <group name="elbow"><joint name="leftElbowPitch"/></group>
    <group name="forearm"><joint name="leftForearmYaw"/></group>
    <group name="wrist"><joint name="leftWristRoll"/><joint name="leftWristPitch"/></group>
  </arm>
  <pose joint="leftShoulderPitch" q="0.082983086615836019"/>
  <pose joint="leftShoulderRoll" q="-1.1833095625238765"/>
  <pose joint="leftShoulderYaw" q="-0.03141804646424818"/>
  <pose joint="leftElbowPitch" q="-0.16505940850998818"/>
  <pose joint="rightShoulderPitch" q="0.083091067935321436"/>
  <pose joint="rightShoulderRoll" q="1.1801462390734905"/>
  <pose joint="rightShoulderYaw" q="-0.031702555804568537"/>
  <pose joint="rightElbowPitch" q="0.16505951914664949"/>
</curation>
