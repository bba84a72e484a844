<mujoco>
  <include file="urdf_no_links.urdf"/>
  <worldbody><body/></worldbody>
</mujoco>
