<curation robot="poppy_humanoid" file="Poppy_Humanoid.URDF" base="pelvis" rotation="0 0 1.5707963267948966">
  <note>SolidWorks export: +x points to the robot left and it faces -y: rotation yaw = pi/2 gives the canonical frame. Torso abs_y/x/z and bust_y/x (5); neck head_z/head_y. l_arm_z is the humeral rotation (upper_arm). No wrist or hand body: hand point = twice the forearm link COM offset along its dominant axis (0 0.2143 0 in l/r_forearm).</note>
  <group name="torso"><joint name="abs_y"/><joint name="abs_x"/><joint name="abs_z"/><joint name="bust_y"/><joint name="bust_x"/></group>
  <group name="neck"><joint name="head_z"/><joint name="head_y"/></group>
  <arm side="right" hand="r_forearm" hand_point="0 0.21429999999999999 0">
    <group name="girdle"/>
    <group name="shoulder"><joint name="r_shoulder_y"/><joint name="r_shoulder_x"/></group>
    <group name="upper_arm"><joint name="r_arm_z"/></group>
    <group name="elbow"><joint name="r_elbow_y"/></group>
    <group name="forearm"/>
    <group name="wrist"/>
  </arm>
  <arm side="left" hand="l_forearm" hand_point="0 0.21429999999999999 0">
    <group name="girdle"/>
    <group name="shoulder"><joint name="l_shoulder_y"/><joint name="l_shoulder_x"/></group>
    <group name="upper_arm"><joint name="l_arm_z"/></group>
    <group name="elbow"><joint name="l_elbow_y"/></group>
    <group name="forearm"/>
    <group name="wrist"/>
  </arm>
  <pose joint="l_shoulder_y" q="1.5277442175693685"/>
  <pose joint="l_shoulder_x" q="1.0855581395884131"/>
  <pose joint="l_arm_z" q="0.015081524690607829"/>
  <pose joint="l_elbow_y" q="0.0174532925199"/>
  <pose joint="r_shoulder_y" q="-1.5290262133549279"/>
  <pose joint="r_shoulder_x" q="1.0860788861528414"/>
  <pose joint="r_arm_z" q="-0.054390259710791158"/>
  <pose joint="r_elbow_y" q="-0.0174532925199"/>
</curation>
