<mujoco>
  <worldbody>
    <body pos="0 zero 1"/>
  </worldbody>
</mujoco>
