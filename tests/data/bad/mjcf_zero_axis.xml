<mujoco>
  <worldbody>
    <body>
      <joint axis="0 0 0"/>
    </body>
  </worldbody>
</mujoco>
