<robot name="r">
  <link name="base"/>
  <link name="arm"/>
  <link name="loose"/>
  <joint name="j" type="fixed">
    <parent link="base"/>
    <child link="arm"/>
  </joint>
</robot>
