<curation robot="jaxon" file="jaxon_jvrc.urdf" base="BODY">
  <note>CHEST_JOINT0-2 torso; HEAD_JOINT0-1 neck (RANGE_JOINT is a sensor, not curated). 8-DoF arms: JOINT0 is at the chest-side collar but is curated as the first shoulder joint (the paper counts 3 shoulder joints max; JOINT0-2 share the shoulder region); JOINT3 turns about the upper arm down the arm (upper_arm); JOINT4 elbow; JOINT5 forearm; JOINT6-7 wrist. F_JOINTs (grippers) not curated.</note>
  <group name="torso"><joint name="CHEST_JOINT0"/><joint name="CHEST_JOINT1"/><joint name="CHEST_JOINT2"/></group>
  <group name="neck"><joint name="HEAD_JOINT0"/><joint name="HEAD_JOINT1"/></group>
  <arm side="right" hand="RARM_LINK7">
    <group name="girdle"/>
    <group name="shoulder"><joint name="RARM_JOINT0"/><joint name="RARM_JOINT1"/><joint name="RARM_JOINT2"/></group>
    <group name="upper_arm"><joint name="RARM_JOINT3"/></group>
    <group name="elbow"><joint name="RARM_JOINT4"/></group>
    <group name="forearm"><joint name="RARM_JOINT5"/></group>
    <group name="wrist"><joint name="RARM_JOINT6"/><joint name="RARM_JOINT7"/></group>
  </arm>
  <arm side="left" hand="LARM_LINK7">
    <group name="girdle"/>
    <group name="shoulder"><joint name="LARM_JOINT0"/><joint name="LARM_JOINT1"/><joint name="LARM_JOINT2"/></group>
    <group name="upper_arm"><joint name="LARM_JOINT3"/></group>
    <group name="elbow"><joint name="LARM_JOINT4"/></group>
    <group name="forearm"><joint name="LARM_JOINT5"/></group>
    <group name="wrist"><joint name="LARM_JOINT6"/><joint name="LARM_JOINT7"/></group>
  </arm>
  <pose joint="LARM_JOINT0" q="-1.2082130286020112"/>
  <pose joint="LARM_JOINT1" q="-2.62617441578799"/>
  <pose joint="LARM_JOINT2" q="3.1415899999999999"/>
  <pose joint="LARM_JOINT3" q="-1.8833511393101436"/>
  <pose joint="LARM_JOINT4" q="-0.16958682400317587"/>
  <pose joint="RARM_JOINT0" q="0.66793236790605903"/>
  <pose joint="RARM_JOINT1" q="0.36803538175926681"/>
  <pose joint="RARM_JOINT2" q="-0.2762"/>
  <pose joint="RARM_JOINT3" q="-0.77181564046132767"/>
  <pose joint="RARM_JOINT4" q="-0.085288619476463406"/>
</curation>
