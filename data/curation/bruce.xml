<curation robot="bruce" file="bruce.xml" base="base_link">
  <note>No torso or neck joint. No wrist or hand body: hand point = twice the forearm link COM offset along its dominant axis (0.0436 0 0 in elbow_pitch_link), a documented estimate of the forearm end.</note>
  <group name="torso"/>
  <group name="neck"/>
  <arm side="right" hand="elbow_pitch_link_r" hand_point="0.0436 0 0">
    <group name="girdle"/>
    <group name="shoulder"><joint name="shoulder_pitch_r"/><joint name="shoulder_roll_r"/></group>
    <group name="upper_arm"/>
    <group name="elbow"><joint name="elbow_pitch_r"/></group>
    <group name="forearm"/>
    <group name="wrist"/>
  </arm>
  <arm side="left" hand="elbow_pitch_link_l" hand_point="0.0436 0 0">
    <group name="girdle"/>
    <group name="shoulder"><joint name="shoulder_pitch_l"/><joint name="shoulder_roll_l"/></group>
    <group name="upper_arm"/>
    <group name="elbow"><joint name="elbow_pitch_l"/></group>
    <group name="forearm"/>
    <group name="wrist"/>
  </arm>
  <pose joint="shoulder_pitch_l" q="3.0988434242008944"/>
  <pose joint="shoulder_roll_l" q="1.0131801931741997"/>
  <pose joint="elbow_pitch_l" q="-0.019785387290562464"/>
  <pose joint="shoulder_pitch_r" q="-3.0883713472604395"/>
  <pose joint="shoulder_roll_r" q="-1.012965471243481"/>
  <pose joint="elbow_pitch_r" q="0.052710044194075142"/>
</curation>
