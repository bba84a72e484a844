<mujoco>
  <compiler eulerseq="xyw"/>
  <worldbody><body/></worldbody>
</mujoco>
