<mujoco>
  <compiler autolimits="yes"/>
  <worldbody><body/></worldbody>
</mujoco>
