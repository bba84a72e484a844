<mujoco>
  <worldbody>
    <body>
      <include file="mjcf_include_cycle.xml"/>
    </body>
  </worldbody>
</mujoco>
