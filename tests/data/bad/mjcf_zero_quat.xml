<mujoco>
  <worldbody>
    <body quat="0 0 0 0"/>
  </worldbody>
</mujoco>
