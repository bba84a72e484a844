<mujoco>
  <worldbody>
    <joint/>
    <body/>
  </worldbody>
</mujoco>
