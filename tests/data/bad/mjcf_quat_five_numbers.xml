<mujoco>
  <worldbody>
    <body quat="1 0 0 0 0"/>
  </worldbody>
</mujoco>
