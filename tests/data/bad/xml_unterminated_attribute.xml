<mujoco>
  <worldbody>
    <body name="a/>
  </worldbody>
</mujoco>
