<curation robot="alex" file="20240808_Alex_Nubs.urdf" base="Pelvis">
  <note>No legs: the pelvis is the base the spine (SpineYaw/Roll/Pitch) starts from. Two wrist joints per arm (WristYaw, WristRoll); the &quot;nub&quot; hand body is the wrist roll link.</note>
  <group name="torso"><joint name="SpineYaw"/><joint name="SpineRoll"/><joint name="SpinePitch"/></group>
  <group name="neck"><joint name="NeckYaw"/><joint name="NeckPitch"/></group>
  <arm side="right" hand="RightWristRollLink">
    <group name="girdle"/>
    <group name="shoulder"><joint name="RightShoulderPitch"/><joint name="RightShoulderRoll"/><joint name="RightShoulderYaw"/></group>
    <group name="upper_arm"/>
    <group name="elbow"><joint name="RightElbowPitch"/></group>
    <group name="forearm"/>
    <group name="wrist"><joint name="RightWristYaw"/><joint name="RightWristRoll"/></group>
  </arm>
  <arm side="left" hand="LeftWristRollLink">
    <group name="girdle"/>
    <group name="shoulder"><joint name="LeftShoulderPitch"/><joint name="LeftShoulderRoll"/><joint name="LeftShoulderYaw"/></group>
    <group name="upper_arm"/>
    <group name="elbow"><joint name="LeftElbowPitch"/></group>
    <group name="forearm"/>
    <group name="wrist"><joint name="LeftWristYaw"/><joint name="LeftWristRoll"/></group>
  </arm>
  <pose joint="LeftShoulderPitch" q="0.049138379413261525"/>
  <pose joint="LeftShoulderRoll" q="0.34828744321453586"/>
  <pose joint="LeftShoulderYaw" q="-0.015645815914626337"/>
  <pose joint="LeftElbowPitch" q="-0.16600200955405883"/>
  <pose joint="RightShoulderPitch" q="0.049256303210784592"/>
  <pose joint="RightShoulderRoll" q="-0.34705272092300693"/>
  <pose joint="RightShoulderYaw" q="0.018051512245483622"/>
  <pose joint="RightElbowPitch" q="-0.16629263333208658"/>
</curation>
