<?xml version="1.0"?>
<!-- A floating base and a planar joint, the URDF joint types MuJoCo 2.2.2 imports as a free joint and
     as two slides and a hinge (test_mujoco_models compares lego's reading with MuJoCo's, live). -->
<robot name="planar_floating">
  <link name="world"/>
  <link name="base"/>
  <link name="sled"/>
  <link name="arm"/>
  <link name="flipped"/>
  <joint name="free" type="floating">
    <parent link="world"/><child link="base"/>
    <origin xyz="0.1 -0.2 1.0" rpy="0.3 -0.2 0.5"/>
  </joint>
  <joint name="slide_plane" type="planar">
    <parent link="base"/><child link="sled"/>
    <origin xyz="0.5 0 0" rpy="0 0.4 0"/>
    <axis xyz="0.2 1 0.3"/>
  </joint>
  <joint name="elbow" type="revolute">
    <parent link="sled"/><child link="arm"/>
    <origin xyz="0 0 0.3"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
  <joint name="down_plane" type="planar">
    <parent link="arm"/><child link="flipped"/>
    <origin xyz="0 0.2 0"/>
    <axis xyz="0 0 -1"/>
  </joint>
</robot>
