<mujoco>
  <!-- comment never closed
  <worldbody/>
</mujoco>
