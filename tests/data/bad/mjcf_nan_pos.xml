<mujoco>
  <worldbody>
    <body pos="0 nan 1"/>
  </worldbody>
</mujoco>
