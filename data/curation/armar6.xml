<curation robot="armar6" file="armar6.urdf" base="platform">
  <note>Community ARMAR-6 (cram2). Prismatic torso_joint not curated (screw slots are revolute). arm_t12 (at the chest, y = 0.09) is the clavicle (girdle); t23/t34/t45 meet at the shoulder (t45 turns about the upper arm but sits at the shoulder, so shoulder group); t56 elbow; t67 forearm rotation; t78, t8 wrist. Continuous joints treated as unlimited.</note>
  <group name="torso"/>
  <group name="neck"><joint name="neck_1_yaw"/><joint name="neck_2_pitch"/></group>
  <arm side="right" hand="Hand R Palm">
    <group name="girdle"><joint name="arm_t12_joint_r1"/></group>
    <group name="shoulder"><joint name="arm_t23_joint_r1"/><joint name="arm_t34_joint_r1"/><joint name="arm_t45_joint_r1"/></group>
    <group name="upper_arm"/>
    <group name="elbow"><joint name="arm_t56_joint_r1"/></group>
    <group name="forearm"><joint name="arm_t67_joint_r1"/></group>
    <group name="wrist"><joint name="arm_t78_joint_r1"/><joint name="arm_t8_joint_r1"/></group>
  </arm>
  <arm side="left" hand="Hand L Palm">
    <group name="girdle"><joint name="arm_t12_joint_r0"/></group>
    <group name="shoulder"><joint name="arm_t23_joint_r0"/><joint name="arm_t34_joint_r0"/><joint name="arm_t45_joint_r0"/></group>
    <group name="upper_arm"/>
    <group name="elbow"><joint name="arm_t56_joint_r0"/></group>
    <group name="forearm"><joint name="arm_t67_joint_r0"/></group>
    <group name="wrist"><joint name="arm_t78_joint_r0"/><joint name="arm_t8_joint_r0"/></group>
  </arm>
  <pose joint="arm_t23_joint_r0" q="-3.0032637139255494"/>
  <pose joint="arm_t34_joint_r0" q="2.6203832567516594"/>
  <pose joint="arm_t45_joint_r0" q="-3.1772883596861279"/>
  <pose joint="arm_t56_joint_r0" q="0.13367242854461953"/>
  <pose joint="arm_t23_joint_r1" q="-0.1383289379639675"/>
  <pose joint="arm_t34_joint_r1" q="-0.0023894533480070279"/>
  <pose joint="arm_t45_joint_r1" q="3.1772883529699234"/>
  <pose joint="arm_t56_joint_r1" q="0.13367242854461245"/>
</curation>
