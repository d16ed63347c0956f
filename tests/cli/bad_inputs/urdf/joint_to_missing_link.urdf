<robot name="r">
  <link name="base_link"/>
  <joint name="j" type="revolute">
    <parent link="base_link"/><child link="ghost"/>
    <axis xyz="0 0 1"/><limit lower="0" upper="1" effort="1" velocity="1"/>
  </joint>
</robot>
