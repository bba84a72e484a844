<mujoco>
  <default>
    <default>
      <joint/>
    </default>
  </default>
  <worldbody><body/></worldbody>
</mujoco>
