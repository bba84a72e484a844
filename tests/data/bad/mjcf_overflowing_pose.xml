<mujoco>
  <worldbody>
    <body pos="1e308 0 0">
      <body pos="1e308 0 0">
        <joint/>
      </body>
    </body>
  </worldbody>
</mujoco>
