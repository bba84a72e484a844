<mujoco>
  <worldbody>
    <body>
      <joint type="screw"/>
    </body>
  </worldbody>
</mujoco>
