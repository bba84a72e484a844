<curation robot="nextage" file="NextageOpen.urdf" base="WAIST">
  <note>CHEST_JOINT0 torso yaw; HEAD_JOINT0-1. 6-DoF arms: JOINT0 shoulder yaw, JOINT1 shoulder pitch, JOINT2 elbow, JOINT3 turns about the forearm (forearm), JOINT4-5 wrist.</note>
  <group name="torso"><joint name="CHEST_JOINT0"/></group>
  <group name="neck"><joint name="HEAD_JOINT0"/><joint name="HEAD_JOINT1"/></group>
  <arm side="right" hand="RARM_JOINT5_Link">
    <group name="girdle"/>
    <group name="shoulder"><joint name="RARM_JOINT0"/><joint name="RARM_JOINT1"/></group>
    <group name="upper_arm"/>
    <group name="elbow"><joint name="RARM_JOINT2"/></group>
    <group name="forearm"><joint name="RARM_JOINT3"/></group>
    <group name="wrist"><joint name="RARM_JOINT4"/><joint name="RARM_JOINT5"/></group>
  </arm>
  <arm side="left" hand="LARM_JOINT5_Link">
    <group name="girdle"/>
    <group name="shoulder"><joint name="LARM_JOINT0"/><joint name="LARM_JOINT1"/></group>
    <group name="upper_arm"/>
    <group name="elbow"><joint name="LARM_JOINT2"/></group>
    <group name="forearm"><joint name="LARM_JOINT3"/></group>
    <group name="wrist"><joint name="LARM_JOINT4"/><joint name="LARM_JOINT5"/></group>
  </arm>
  <pose joint="LARM_JOINT0" q="1.2524776747030755"/>
  <pose joint="LARM_JOINT1" q="-0.57582617509710043"/>
  <pose joint="LARM_JOINT2" q="-0.52730549466107535"/>
  <pose joint="RARM_JOINT0" q="1.1420329644402607"/>
  <pose joint="RARM_JOINT1" q="0.93583801999358418"/>
  <pose joint="RARM_JOINT2" q="-0.55851805989693237"/>
</curation>
