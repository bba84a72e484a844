<mujoco>
  <compiler angle="grad"/>
  <worldbody><body/></worldbody>
</mujoco>
