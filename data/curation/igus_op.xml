<curation robot="igus_op" file="igus_op.urdf" base="trunk_link">
  <note>No torso joint; neck_yaw, head_pitch. Continuous joints (no limits). No wrist or hand body: hand point = twice the lower-arm link COM offset along its dominant axis (0 0 -0.118).</note>
  <group name="torso"/>
  <group name="neck"><joint name="neck_yaw"/><joint name="head_pitch"/></group>
  <arm side="right" hand="right_lower_arm_link" hand_point="0 0 -0.11799999999999999">
    <group name="girdle"/>
    <group name="shoulder"><joint name="right_shoulder_pitch"/><joint name="right_shoulder_roll"/></group>
    <group name="upper_arm"/>
    <group name="elbow"><joint name="right_elbow_pitch"/></group>
    <group name="forearm"/>
    <group name="wrist"/>
  </arm>
  <arm side="left" hand="left_lower_arm_link" hand_point="0 0 -0.11799999999999999">
    <group name="girdle"/>
    <group name="shoulder"><joint name="left_shoulder_pitch"/><joint name="left_shoulder_roll"/></group>
    <group name="upper_arm"/>
    <group name="elbow"><joint name="left_elbow_pitch"/></group>
    <group name="forearm"/>
    <group name="wrist"/>
  </arm>
  <pose joint="left_shoulder_pitch" q="2.9752586088654231"/>
  <pose joint="left_shoulder_roll" q="2.7076266169430934"/>
  <pose joint="left_elbow_pitch" q="-0.11906410775978366"/>
  <pose joint="right_shoulder_pitch" q="-3.3388216063289713"/>
  <pose joint="right_shoulder_roll" q="3.5642108407822324"/>
  <pose joint="right_elbow_pitch" q="-0.18572573867323411"/>
</curation>
