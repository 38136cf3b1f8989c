<?xml version="1.0"?>
<!-- RoboDojo's small test arm (our own, no third-party parts): a fixed pedestal, a shoulder yaw
     (revolute about z), an upper arm whose collision is a mesh (meshes/upper_arm.obj, a hexagonal
     prism; its inertia has a product term, so the loader diagonalises it), an elbow pitch
     (revolute about y), a forearm made of a cylinder and a sphere (a compound), a continuous wrist
     roll, a slide for the hand (prismatic) and a tool tip welded on by a fixed joint. -->
<robot name="test_arm">
  <link name="pedestal">
    <collision><origin xyz="0 0 0.05"/><geometry><box size="0.2 0.2 0.1"/></geometry></collision>
  </link>

  <joint name="shoulder" type="revolute">
    <parent link="pedestal"/><child link="upper_arm"/>
    <origin xyz="0 0 0.1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6" upper="2.6" effort="40" velocity="3"/>
    <dynamics damping="0.1"/>
  </joint>
  <link name="upper_arm">
    <inertial><origin xyz="0 0 0.15"/><mass value="1.2"/>
      <inertia ixx="0.0095" ixy="0.0004" ixz="0" iyy="0.0095" iyz="0" izz="0.001"/></inertial>
    <collision><geometry><mesh filename="meshes/upper_arm.obj"/></geometry></collision>
  </link>

  <joint name="elbow" type="revolute">
    <parent link="upper_arm"/><child link="forearm"/>
    <origin xyz="0 0 0.3" rpy="0 1.570796 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0" upper="2.0" effort="20" velocity="3"/>
  </joint>
  <link name="forearm">
    <inertial><origin xyz="0 0 0.13"/><mass value="0.6"/>
      <inertia ixx="0.0042" ixy="0" ixz="0" iyy="0.0042" iyz="0" izz="0.0004"/></inertial>
    <collision><origin xyz="0 0 0.125"/><geometry><cylinder radius="0.03" length="0.25"/></geometry></collision>
    <collision><origin xyz="0 0 0.25"/><geometry><sphere radius="0.035"/></geometry></collision>
  </link>

  <joint name="wrist" type="continuous">
    <parent link="forearm"/><child link="wrist_link"/>
    <origin xyz="0 0 0.25"/>
    <axis xyz="0 0 1"/>
    <limit effort="5" velocity="6"/>
  </joint>
  <link name="wrist_link">
    <inertial><origin xyz="0 0 0.02"/><mass value="0.1"/>
      <inertia ixx="0.00005" ixy="0" ixz="0" iyy="0.00005" iyz="0" izz="0.00004"/></inertial>
    <collision><origin xyz="0 0 0.02"/><geometry><box size="0.05 0.05 0.04"/></geometry></collision>
  </link>

  <joint name="slide" type="prismatic">
    <parent link="wrist_link"/><child link="hand"/>
    <origin xyz="0 0 0.04"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="0.05" effort="30" velocity="0.5"/>
  </joint>
  <link name="hand">
    <inertial><origin xyz="0 0 0.025"/><mass value="0.15"/>
      <inertia ixx="0.00004" ixy="0" ixz="0" iyy="0.00004" iyz="0" izz="0.00003"/></inertial>
    <collision><origin xyz="0 0 0.025"/><geometry><box size="0.04 0.04 0.05"/></geometry></collision>
  </link>

  <joint name="tool_mount" type="fixed">
    <parent link="hand"/><child link="tool"/>
    <origin xyz="0 0 0.06"/>
  </joint>
  <link name="tool">
    <inertial><mass value="0.02"/><inertia ixx="0.000002" ixy="0" ixz="0" iyy="0.000002" iyz="0" izz="0.000002"/></inertial>
    <collision><geometry><sphere radius="0.015"/></geometry></collision>
  </link>
</robot>
