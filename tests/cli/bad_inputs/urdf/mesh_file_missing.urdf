<robot name="r">
  <link name="base_link">
    <collision><geometry><mesh filename="no_such_mesh.stl"/></geometry></collision>
  </link>
</robot>
