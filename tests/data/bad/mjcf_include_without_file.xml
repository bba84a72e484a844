<mujoco>
  <worldbody>
    <include/>
  </worldbody>
</mujoco>
