<?xml version="1.0"?>
<!-- The ML-Agents Crawler (crawler-spec §1.1-1.2, §3.1) as a URDF, z up, x forward: a 20 kg sphere
     body and four legs at azimuths 225, 135, 45 and 315 degrees (leg0..leg3), each a hip yaw link
     (0.05 kg, no collider), a thigh (2 kg) and a shin (1 kg). URDF has no capsule, so each leg
     part collides as a cylinder with a sphere at each end (the capsule's shape); the inertias are
     the capsules'. Hip yaw +-20 deg, hip lift -60..0 deg (negative raises the thigh), knee
     0..150 deg (positive folds the shin down); effort 20000 (the spec's maxJointForceLimit),
     velocity 30 rad/s (the motor's rhs clamp). Written for RoboDojo from the spec. -->
<robot name="crawler">
  <link name="body">
    <inertial><origin xyz="0 0 0"/><mass value="20"/>
      <inertia ixx="2" ixy="0" ixz="0" iyy="2" iyz="0" izz="2"/></inertial>
    <collision><geometry><sphere radius="0.5"/></geometry></collision>
  </link>

  <!-- leg0 at 225 degrees -->
  <joint name="leg0_hip_yaw" type="revolute">
    <parent link="body"/><child link="leg0_hip"/>
    <origin xyz="-0.282843 -0.282843 -0.15" rpy="0 0 3.926991"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.349066" upper="0.349066" effort="20000" velocity="30"/>
  </joint>
  <link name="leg0_hip">
    <inertial><mass value="0.05"/><inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/></inertial>
  </link>
  <joint name="leg0_hip_lift" type="revolute">
    <parent link="leg0_hip"/><child link="leg0_thigh"/>
    <origin xyz="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.047198" upper="0" effort="20000" velocity="30"/>
  </joint>
  <link name="leg0_thigh">
    <inertial><origin xyz="0.415 0 0"/><mass value="2"/>
      <inertia ixx="0.021441" ixy="0" ixz="0" iyy="0.133598" iyz="0" izz="0.133598"/></inertial>
    <collision><origin xyz="0.415 0 0" rpy="0 1.570796 0"/><geometry><cylinder radius="0.15" length="0.65"/></geometry></collision>
    <collision><origin xyz="0.09 0 0"/><geometry><sphere radius="0.15"/></geometry></collision>
    <collision><origin xyz="0.74 0 0"/><geometry><sphere radius="0.15"/></geometry></collision>
  </link>
  <joint name="leg0_knee" type="revolute">
    <parent link="leg0_thigh"/><child link="leg0_shin"/>
    <origin xyz="0.83 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="2.617994" effort="20000" velocity="30"/>
  </joint>
  <link name="leg0_shin">
    <inertial><origin xyz="0.75 0 0"/><mass value="1"/>
      <inertia ixx="0.010929" ixy="0" ixz="0" iyy="0.170036" iyz="0" izz="0.170036"/></inertial>
    <collision><origin xyz="0.75 0 0" rpy="0 1.570796 0"/><geometry><cylinder radius="0.15" length="1.2"/></geometry></collision>
    <collision><origin xyz="0.15 0 0"/><geometry><sphere radius="0.15"/></geometry></collision>
    <collision><origin xyz="1.35 0 0"/><geometry><sphere radius="0.15"/></geometry></collision>
  </link>

  <!-- leg1 at 135 degrees -->
  <joint name="leg1_hip_yaw" type="revolute">
    <parent link="body"/><child link="leg1_hip"/>
    <origin xyz="-0.282843 0.282843 -0.15" rpy="0 0 2.356194"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.349066" upper="0.349066" effort="20000" velocity="30"/>
  </joint>
  <link name="leg1_hip">
    <inertial><mass value="0.05"/><inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/></inertial>
  </link>
  <joint name="leg1_hip_lift" type="revolute">
    <parent link="leg1_hip"/><child link="leg1_thigh"/>
    <origin xyz="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.047198" upper="0" effort="20000" velocity="30"/>
  </joint>
  <link name="leg1_thigh">
    <inertial><origin xyz="0.415 0 0"/><mass value="2"/>
      <inertia ixx="0.021441" ixy="0" ixz="0" iyy="0.133598" iyz="0" izz="0.133598"/></inertial>
    <collision><origin xyz="0.415 0 0" rpy="0 1.570796 0"/><geometry><cylinder radius="0.15" length="0.65"/></geometry></collision>
    <collision><origin xyz="0.09 0 0"/><geometry><sphere radius="0.15"/></geometry></collision>
    <collision><origin xyz="0.74 0 0"/><geometry><sphere radius="0.15"/></geometry></collision>
  </link>
  <joint name="leg1_knee" type="revolute">
    <parent link="leg1_thigh"/><child link="leg1_shin"/>
    <origin xyz="0.83 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="2.617994" effort="20000" velocity="30"/>
  </joint>
  <link name="leg1_shin">
    <inertial><origin xyz="0.75 0 0"/><mass value="1"/>
      <inertia ixx="0.010929" ixy="0" ixz="0" iyy="0.170036" iyz="0" izz="0.170036"/></inertial>
    <collision><origin xyz="0.75 0 0" rpy="0 1.570796 0"/><geometry><cylinder radius="0.15" length="1.2"/></geometry></collision>
    <collision><origin xyz="0.15 0 0"/><geometry><sphere radius="0.15"/></geometry></collision>
    <collision><origin xyz="1.35 0 0"/><geometry><sphere radius="0.15"/></geometry></collision>
  </link>

  <!-- leg2 at 45 degrees -->
  <joint name="leg2_hip_yaw" type="revolute">
    <parent link="body"/><child link="leg2_hip"/>
    <origin xyz="0.282843 0.282843 -0.15" rpy="0 0 0.785398"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.349066" upper="0.349066" effort="20000" velocity="30"/>
  </joint>
  <link name="leg2_hip">
    <inertial><mass value="0.05"/><inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/></inertial>
  </link>
  <joint name="leg2_hip_lift" type="revolute">
    <parent link="leg2_hip"/><child link="leg2_thigh"/>
    <origin xyz="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.047198" upper="0" effort="20000" velocity="30"/>
  </joint>
  <link name="leg2_thigh">
    <inertial><origin xyz="0.415 0 0"/><mass value="2"/>
      <inertia ixx="0.021441" ixy="0" ixz="0" iyy="0.133598" iyz="0" izz="0.133598"/></inertial>
    <collision><origin xyz="0.415 0 0" rpy="0 1.570796 0"/><geometry><cylinder radius="0.15" length="0.65"/></geometry></collision>
    <collision><origin xyz="0.09 0 0"/><geometry><sphere radius="0.15"/></geometry></collision>
    <collision><origin xyz="0.74 0 0"/><geometry><sphere radius="0.15"/></geometry></collision>
  </link>
  <joint name="leg2_knee" type="revolute">
    <parent link="leg2_thigh"/><child link="leg2_shin"/>
    <origin xyz="0.83 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="2.617994" effort="20000" velocity="30"/>
  </joint>
  <link name="leg2_shin">
    <inertial><origin xyz="0.75 0 0"/><mass value="1"/>
      <inertia ixx="0.010929" ixy="0" ixz="0" iyy="0.170036" iyz="0" izz="0.170036"/></inertial>
    <collision><origin xyz="0.75 0 0" rpy="0 1.570796 0"/><geometry><cylinder radius="0.15" length="1.2"/></geometry></collision>
    <collision><origin xyz="0.15 0 0"/><geometry><sphere radius="0.15"/></geometry></collision>
    <collision><origin xyz="1.35 0 0"/><geometry><sphere radius="0.15"/></geometry></collision>
  </link>

  <!-- leg3 at 315 degrees -->
  <joint name="leg3_hip_yaw" type="revolute">
    <parent link="body"/><child link="leg3_hip"/>
    <origin xyz="0.282843 -0.282843 -0.15" rpy="0 0 5.497787"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.349066" upper="0.349066" effort="20000" velocity="30"/>
  </joint>
  <link name="leg3_hip">
    <inertial><mass value="0.05"/><inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/></inertial>
  </link>
  <joint name="leg3_hip_lift" type="revolute">
    <parent link="leg3_hip"/><child link="leg3_thigh"/>
    <origin xyz="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.047198" upper="0" effort="20000" velocity="30"/>
  </joint>
  <link name="leg3_thigh">
    <inertial><origin xyz="0.415 0 0"/><mass value="2"/>
      <inertia ixx="0.021441" ixy="0" ixz="0" iyy="0.133598" iyz="0" izz="0.133598"/></inertial>
    <collision><origin xyz="0.415 0 0" rpy="0 1.570796 0"/><geometry><cylinder radius="0.15" length="0.65"/></geometry></collision>
    <collision><origin xyz="0.09 0 0"/><geometry><sphere radius="0.15"/></geometry></collision>
    <collision><origin xyz="0.74 0 0"/><geometry><sphere radius="0.15"/></geometry></collision>
  </link>
  <joint name="leg3_knee" type="revolute">
    <parent link="leg3_thigh"/><child link="leg3_shin"/>
    <origin xyz="0.83 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="2.617994" effort="20000" velocity="30"/>
  </joint>
  <link name="leg3_shin">
    <inertial><origin xyz="0.75 0 0"/><mass value="1"/>
      <inertia ixx="0.010929" ixy="0" ixz="0" iyy="0.170036" iyz="0" izz="0.170036"/></inertial>
    <collision><origin xyz="0.75 0 0" rpy="0 1.570796 0"/><geometry><cylinder radius="0.15" length="1.2"/></geometry></collision>
    <collision><origin xyz="0.15 0 0"/><geometry><sphere radius="0.15"/></geometry></collision>
    <collision><origin xyz="1.35 0 0"/><geometry><sphere radius="0.15"/></geometry></collision>
  </link>
</robot>
