<curation robot="romeo" file="romeo.urdf" base="base_link">
  <note>example-robot-data Romeo; arms point forward at the reference. TrunkYaw torso; NeckYaw, NeckPitch, HeadPitch, HeadRoll neck (4). ShoulderPitch, ShoulderYaw shoulder; ElbowRoll turns about the upper arm (upper_arm); ElbowYaw is the elbow flexion; WristRoll (about the forearm, named wrist), WristYaw, WristPitch wrist. Legs, eyes and fingers not curated.</note>
  <group name="torso"><joint name="TrunkYaw"/></group>
  <group name="neck"><joint name="NeckYaw"/><joint name="NeckPitch"/><joint name="HeadPitch"/><joint name="HeadRoll"/></group>
  <arm side="right" hand="r_wrist">
    <group name="girdle"/>
    <group name="shoulder"><joint name="RShoulderPitch"/><joint name="RShoulderYaw"/></group>
    <group name="upper_arm"><joint name="RElbowRoll"/></group>
    <group name="elbow"><joint name="RElbowYaw"/></group>
    <group name="forearm"/>
    <group name="wrist"><joint name="RWristRoll"/><joint name="RWristYaw"/><joint name="RWristPitch"/></group>
  </arm>
  <arm side="left" hand="l_wrist">
    <group name="girdle"/>
    <group name="shoulder"><joint name="LShoulderPitch"/><joint name="LShoulderYaw"/></group>
    <group name="upper_arm"><joint name="LElbowRoll"/></group>
    <group name="elbow"><joint name="LElbowYaw"/></group>
    <group name="forearm"/>
    <group name="wrist"><joint name="LWristRoll"/><joint name="LWristYaw"/><joint name="LWristPitch"/></group>
  </arm>
  <pose joint="LShoulderPitch" q="1.8896305226042898"/>
  <pose joint="LShoulderYaw" q="0.19759247608642211"/>
  <pose joint="LElbowRoll" q="-2.0943999999999998"/>
  <pose joint="LElbowYaw" q="0"/>
  <pose joint="RShoulderPitch" q="1.9238795217342726"/>
  <pose joint="RShoulderYaw" q="-0.1850649577591196"/>
  <pose joint="RElbowRoll" q="2.0943999999999998"/>
  <pose joint="RElbowYaw" q="0.032463363653188859"/>
</curation>
