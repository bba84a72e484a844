<mujoco>
  <worldbody>
    <body>
      <joint limited="yes" range="-1 1"/>
    </body>
  </worldbody>
</mujoco>
