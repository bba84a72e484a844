<curation robot="pepper" file="pepper.urdf" base="base_link">
  <note>Wheeled base. KneePitch, HipPitch, HipRoll tilt the whole upper body from the base: they are the torso (named as legs, so the automatic curator misses them). Arms point forward at the reference. ElbowYaw turns about the upper arm (upper_arm); ElbowRoll is the elbow; WristYaw (forearm rotation by geometry, named wrist) kept as wrist. Hand and wheel joints not curated.</note>
  <group name="torso"><joint name="KneePitch"/><joint name="HipPitch"/><joint name="HipRoll"/></group>
  <group name="neck"><joint name="HeadYaw"/><joint name="HeadPitch"/></group>
  <arm side="right" hand="r_wrist">
    <group name="girdle"/>
    <group name="shoulder"><joint name="RShoulderPitch"/><joint name="RShoulderRoll"/></group>
    <group name="upper_arm"><joint name="RElbowYaw"/></group>
    <group name="elbow"><joint name="RElbowRoll"/></group>
    <group name="forearm"/>
    <group name="wrist"><joint name="RWristYaw"/></group>
  </arm>
  <arm side="left" hand="l_wrist">
    <group name="girdle"/>
    <group name="shoulder"><joint name="LShoulderPitch"/><joint name="LShoulderRoll"/></group>
    <group name="upper_arm"><joint name="LElbowYaw"/></group>
    <group name="elbow"><joint name="LElbowRoll"/></group>
    <group name="forearm"/>
    <group name="wrist"><joint name="LWristYaw"/></group>
  </arm>
  <pose joint="LShoulderPitch" q="1.6371723635037334"/>
  <pose joint="LShoulderRoll" q="0.47176875423691134"/>
  <pose joint="LElbowYaw" q="-1.6496475678249076"/>
  <pose joint="LElbowRoll" q="-0.0087266500000000007"/>
  <pose joint="RShoulderPitch" q="1.6381137823521701"/>
  <pose joint="RShoulderRoll" q="-0.47161829664024463"/>
  <pose joint="RElbowYaw" q="1.538639324667699"/>
  <pose joint="RElbowRoll" q="0.0087266500000000007"/>
</curation>
