<mujoco>
  <worldbody>
    <body childclass="arm"/>
  </worldbody>
</mujoco>
