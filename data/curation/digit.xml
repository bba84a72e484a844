<curation robot="digit" file="digit-v3.xml" base="base">
  <note>4-DoF arms (shoulder roll/pitch/yaw, elbow); no torso or neck joint, base = torso body named base. Digit forearm and upper arm are strongly offset (the elbow anchor is far from the shoulder–hand line), so the straight-elbow rule is met only approximately.</note>
  <group name="torso"/>
  <group name="neck"/>
  <arm side="right" hand="right-hand">
    <group name="girdle"/>
    <group name="shoulder"><joint name="right-shoulder-roll"/><joint name="right-shoulder-pitch"/><joint name="right-shoulder-yaw"/></group>
    <group name="upper_arm"/>
    <group name="elbow"><joint name="right-elbow"/></group>
    <group name="forearm"/>
    <group name="wrist"/>
  </arm>
  <arm side="left" hand="left-hand">
    <group name="girdle"/>
    <group name="shoulder"><joint name="left-shoulder-roll"/><joint name="left-shoulder-pitch"/><joint name="left-shoulder-yaw"/></group>
    <group name="upper_arm"/>
    <group name="elbow"><joint name="left-elbow"/></group>
    <group name="forearm"/>
    <group name="wrist"/>
  </arm>
  <pose joint="left-shoulder-roll" q="-0.31713904176718483"/>
  <pose joint="left-shoulder-pitch" q="0.70022455680548268"/>
  <pose joint="left-shoulder-yaw" q="0.098876066411332564"/>
  <pose joint="left-elbow" q="1.2814330045291997"/>
  <pose joint="right-shoulder-roll" q="0.31980376508694791"/>
  <pose joint="right-shoulder-pitch" q="-0.73130730852362125"/>
  <pose joint="right-shoulder-yaw" q="-0.052201307973107437"/>
  <pose joint="right-elbow" q="-1.2263026883431047"/>
</curation>
