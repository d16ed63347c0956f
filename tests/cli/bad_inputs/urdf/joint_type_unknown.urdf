<robot name="r">
  <link name="a"/>
  <link name="b"/>
  <joint name="j" type="telescopic">
    <parent link="a"/><child link="b"/>
  </joint>
</robot>
