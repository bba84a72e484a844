<mujoco>
  <worldbody>
    <body>
      <joint range="-inf inf"/>
    </body>
  </worldbody>
</mujoco>
