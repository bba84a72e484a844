<curation robot="themis" file="TH01.urdf" base="BASE_LINK">
  <note>SolidWorks export whose URDF writes lower = upper = 0 on every joint (placeholder limits): solved as unlimited. Arms T-posed in the file. No wrist or hand body: hand point = twice the forearm COM offset along its dominant axis (0.227 0 0 in FOREARM_L/R).</note>
  <group name="torso"/>
  <group name="neck"><joint name="HEAD_YAW"/><joint name="HEAD_PITCH"/></group>
  <arm side="right" hand="FOREARM_R" hand_point="0.22700000000000001 0 0">
    <group name="girdle"/>
    <group name="shoulder"><joint name="SHOULDER_PITCH_R"/><joint name="SHOULDER_ROLL_R"/><joint name="SHOULDER_YAW_R"/></group>
    <group name="upper_arm"/>
    <group name="elbow"><joint name="ELBOW_PITCH_R"/></group>
    <group name="forearm"/>
    <group name="wrist"/>
  </arm>
  <arm side="left" hand="FOREARM_L" hand_point="0.22700000000000001 0 0">
    <group name="girdle"/>
    <group name="shoulder"><joint name="SHOULDER_PITCH_L"/><joint name="SHOULDER_ROLL_L"/><joint name="SHOULDER_YAW_L"/></group>
    <group name="upper_arm"/>
    <group name="elbow"><joint name="ELBOW_PITCH_L"/></group>
    <group name="forearm"/>
    <group name="wrist"/>
  </arm>
  <pose joint="SHOULDER_PITCH_L" q="0.064423272373493309"/>
  <pose joint="SHOULDER_ROLL_L" q="-1.048094658821878"/>
  <pose joint="SHOULDER_YAW_L" q="1.6029905164933829"/>
  <pose joint="ELBOW_PITCH_L" q="-0.05580791117680603"/>
  <pose joint="SHOULDER_PITCH_R" q="0.064420972829414794"/>
  <pose joint="SHOULDER_ROLL_R" q="1.048094640910691"/>
  <pose joint="SHOULDER_YAW_R" q="-1.6029872969626744"/>
  <pose joint="ELBOW_PITCH_R" q="0.055807911176814023"/>
</curation>
