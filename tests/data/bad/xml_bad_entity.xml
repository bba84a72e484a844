<mujoco>
  <worldbody>
    <body name="a&nbsp;b"/>
  </worldbody>
</mujoco>
