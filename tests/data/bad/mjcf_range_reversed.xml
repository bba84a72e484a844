<mujoco>
  <worldbody>
    <body>
      <joint range="1 -1"/>
    </body>
  </worldbody>
</mujoco>
