<mujoco>
  <worldbody name="&#x110000;"/>
</mujoco>
