<mujoco>
  <default>
    <joint type="cardan"/>
  </default>
  <worldbody>
    <body><joint/></body>
  </worldbody>
</mujoco>
