<mujoco model="empty">
  <worldbody/>
</mujoco>
