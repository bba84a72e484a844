<mujoco>
  <worldbody>
    <body name="a" name="b"/>
  </worldbody>
</mujoco>
