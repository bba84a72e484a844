<mujoco>
  <worldbody>
    <replicate count="2"><body/></replicate>
  </worldbody>
</mujoco>
