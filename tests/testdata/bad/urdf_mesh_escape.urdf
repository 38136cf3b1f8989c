<?xml version="1.0"?>
<robot name="r">
  <link name="base">
    <collision><geometry><mesh filename="../../../../etc/passwd"/></geometry></collision>
  </link>
</robot>
