<?xml version="1.0"?>
<!-- barrett3f: a three-finger, four-DOF hand after the Barrett hand (designs/barrett3f/README.md),
     written by tools/hands/make_barrett3f.py: do not edit by hand. Base frame = palm frame:
     front face z = 0, normal +z; finger 3 at (0, -0.025) closes toward +y; fingers 1 and 2 at
     (-0.025, 0.025) and (0.025, 0.025) close toward -y at spread 0. Each link frame has its
     origin at the joint at its base, +y along the link, +z the pad's normal. -->
<robot name="barrett3f">
  <link name="palm">
    <collision>
      <origin xyz="0 0 -0.015" rpy="0 0 0"/>
      <geometry><box size="0.09 0.09 0.03"/></geometry>
    </collision>
  </link>
  <link name="f1_0"/>
  <joint name="f1_spread" type="revolute">
    <parent link="palm"/>
    <child link="f1_0"/>
    <origin xyz="-0.025 0.025 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="1.570796" effort="10" velocity="10"/>
  </joint>
  <link name="f1_1">
    <collision>
      <origin xyz="0 0.035 0" rpy="0 0 0"/>
      <geometry><box size="0.024 0.068 0.02"/></geometry>
    </collision>
  </link>
  <joint name="f1_prox" type="revolute">
    <parent link="f1_0"/>
    <child link="f1_1"/>
    <origin xyz="0 0 0.012" rpy="1.070796 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="2.94" effort="10" velocity="10"/>
  </joint>
  <link name="f1_2">
    <collision>
      <origin xyz="0 0.0295 0" rpy="0 0 0"/>
      <geometry><box size="0.024 0.057 0.02"/></geometry>
    </collision>
  </link>
  <joint name="f1_dist" type="revolute">
    <parent link="f1_1"/>
    <child link="f1_2"/>
    <origin xyz="0 0.07 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.84" effort="10" velocity="10"/>
  </joint>
  <link name="f2_0"/>
  <joint name="f2_spread" type="revolute">
    <parent link="palm"/>
    <child link="f2_0"/>
    <origin xyz="0.025 0.025 0" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="0" upper="1.570796" effort="10" velocity="10"/>
  </joint>
  <link name="f2_1">
    <collision>
      <origin xyz="0 0.035 0" rpy="0 0 0"/>
      <geometry><box size="0.024 0.068 0.02"/></geometry>
    </collision>
  </link>
  <joint name="f2_prox" type="revolute">
    <parent link="f2_0"/>
    <child link="f2_1"/>
    <origin xyz="0 0 0.012" rpy="1.070796 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="2.94" effort="10" velocity="10"/>
  </joint>
  <link name="f2_2">
    <collision>
      <origin xyz="0 0.0295 0" rpy="0 0 0"/>
      <geometry><box size="0.024 0.057 0.02"/></geometry>
    </collision>
  </link>
  <joint name="f2_dist" type="revolute">
    <parent link="f2_1"/>
    <child link="f2_2"/>
    <origin xyz="0 0.07 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.84" effort="10" velocity="10"/>
  </joint>
  <link name="f3_1">
    <collision>
      <origin xyz="0 0.035 0" rpy="0 0 0"/>
      <geometry><box size="0.024 0.068 0.02"/></geometry>
    </collision>
  </link>
  <joint name="f3_prox" type="revolute">
    <parent link="palm"/>
    <child link="f3_1"/>
    <origin xyz="0 -0.025 0.012" rpy="1.070796 0 3.141593"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="2.94" effort="10" velocity="10"/>
  </joint>
  <link name="f3_2">
    <collision>
      <origin xyz="0 0.0295 0" rpy="0 0 0"/>
      <geometry><box size="0.024 0.057 0.02"/></geometry>
    </collision>
  </link>
  <joint name="f3_dist" type="revolute">
    <parent link="f3_1"/>
    <child link="f3_2"/>
    <origin xyz="0 0.07 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.84" effort="10" velocity="10"/>
  </joint>
</robot>
