<mujoco>
  <include file="does_not_exist.xml"/>
  <worldbody><body/></worldbody>
</mujoco>
