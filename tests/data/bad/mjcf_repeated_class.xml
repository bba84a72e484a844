<mujoco>
  <default>
    <default class="a"/>
    <default class="a"/>
  </default>
  <worldbody><body/></worldbody>
</mujoco>
