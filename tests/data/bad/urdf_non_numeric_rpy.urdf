<robot name="r">
  <link name="a"/>
  <link name="b"/>
  <joint name="j" type="fixed">
    <origin rpy="0 0 ${pi/2}"/>
    <parent link="a"/>
    <child link="b"/>
  </joint>
</robot>
