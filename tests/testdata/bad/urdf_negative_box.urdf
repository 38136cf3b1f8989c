<?xml version="1.0"?>
<robot name="r">
  <link name="base">
    <collision><geometry><box size="0.1 -0.1 0.1"/></geometry></collision>
  </link>
</robot>
