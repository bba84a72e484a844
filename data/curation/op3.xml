<curation robot="op3" file="op3.xml" base="body_link">
  <note>No torso joint. No wrist or hand body: hand point = twice the forearm link COM offset along its dominant axis (0 +-0.1407 0 in l/r_el_link).</note>
  <group name="torso"/>
  <group name="neck"><joint name="head_pan"/><joint name="head_tilt"/></group>
  <arm side="right" hand="r_el_link" hand_point="0 -0.14069999999999999 0">
    <group name="girdle"/>
    <group name="shoulder"><joint name="r_sho_pitch"/><joint name="r_sho_roll"/></group>
    <group name="upper_arm"/>
    <group name="elbow"><joint name="r_el"/></group>
    <group name="forearm"/>
    <group name="wrist"/>
  </arm>
  <arm side="left" hand="l_el_link" hand_point="0 0.14069999999999999 0">
    <group name="girdle"/>
    <group name="shoulder"><joint name="l_sho_pitch"/><joint name="l_sho_roll"/></group>
    <group name="upper_arm"/>
    <group name="elbow"><joint name="l_el"/></group>
    <group name="forearm"/>
    <group name="wrist"/>
  </arm>
  <pose joint="l_sho_pitch" q="-3.2582978024946425"/>
  <pose joint="l_sho_roll" q="-1.4006875910558996"/>
  <pose joint="l_el" q="-0.47328669422512032"/>
  <pose joint="r_sho_pitch" q="-3.0974769799058199"/>
  <pose joint="r_sho_roll" q="1.0069599372706908"/>
  <pose joint="r_el" q="-0.16888619505664471"/>
</curation>
