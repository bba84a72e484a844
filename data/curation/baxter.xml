<curation robot="baxter" file="baxter.urdf" base="base">
  <note>No torso joint (fixed pedestal). s0 (shoulder yaw) and s1 (shoulder pitch) are the shoulder; e0 turns about the upper arm (upper_arm); e1 elbow flexion; w0 (a forearm roll by geometry) is kept in the wrist group with w1/w2 as Rethink names it. The arm links carry large offsets, so the straight-elbow rule can only be met approximately.</note>
  <group name="torso"/>
  <group name="neck"><joint name="head_pan"/></group>
  <arm side="right" hand="right_wrist">
    <group name="girdle"/>
    <group name="shoulder"><joint name="right_s0"/><joint name="right_s1"/></group>
    <group name="upper_arm"><joint name="right_e0"/></group>
    <group name="elbow"><joint name="right_e1"/></group>
    <group name="forearm"/>
    <group name="wrist"><joint name="right_w0"/><joint name="right_w1"/><joint name="right_w2"/></group>
  </arm>
  <arm side="left" hand="left_wrist">
    <group name="girdle"/>
    <group name="shoulder"><joint name="left_s0"/><joint name="left_s1"/></group>
    <group name="upper_arm"><joint name="left_e0"/></group>
    <group name="elbow"><joint name="left_e1"/></group>
    <group name="forearm"/>
    <group name="wrist"><joint name="left_w0"/><joint name="left_w1"/><joint name="left_w2"/></group>
  </arm>
  <pose joint="left_s0" q="1.2136755483480195"/>
  <pose joint="left_s1" q="1.0469999999999999"/>
  <pose joint="left_e0" q="-0.92753196190422338"/>
  <pose joint="left_e1" q="0.29035999517554367"/>
  <pose joint="right_s0" q="-1.2529763816391237"/>
  <pose joint="right_s1" q="1.0469999999999999"/>
  <pose joint="right_e0" q="0.80764205341207507"/>
  <pose joint="right_e1" q="0.32781245160040673"/>
</curation>
