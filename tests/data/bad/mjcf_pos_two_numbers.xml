<mujoco>
  <worldbody>
    <body pos="0 1"/>
  </worldbody>
</mujoco>
