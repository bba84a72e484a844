<mujoco>
  <worldbody>
    <body>
      <freejoint/>
      <joint/>
    </body>
  </worldbody>
</mujoco>
