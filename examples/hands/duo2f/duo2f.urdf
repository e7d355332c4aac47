<?xml version="1.0"?>
<!-- duo2f: a planar two-finger gripper with two joints per finger and
     unequal links, written from scratch in docs/tutorial-own-hand.md.
     Base frame = palm frame; the fingers point along +y and close in the
     plane z = 0; a positive joint angle is flexion toward the other finger.
     Each link frame has its origin at its joint centre and is parallel to the
     base frame at q = 0. Proximal link: 50 mm from joint to joint; distal
     link: 30 mm from its joint to the fingertip; both 12 mm wide, with a 4 mm
     joint radius below the link body (the collision box starts at y = 4 mm). -->
<robot name="duo2f">
  <link name="palm">
    <collision>
      <origin xyz="0 -0.01 0" rpy="0 0 0"/>
      <geometry><box size="0.08 0.02 0.02"/></geometry>
    </collision>
  </link>
  <link name="left_1">
    <collision>
      <origin xyz="0 0.025 0" rpy="0 0 0"/>
      <geometry><box size="0.012 0.042 0.02"/></geometry>
    </collision>
  </link>
  <link name="left_2">
    <collision>
      <origin xyz="0 0.017 0" rpy="0 0 0"/>
      <geometry><box size="0.012 0.026 0.02"/></geometry>
    </collision>
  </link>
  <link name="right_1">
    <collision>
      <origin xyz="0 0.025 0" rpy="0 0 0"/>
      <geometry><box size="0.012 0.042 0.02"/></geometry>
    </collision>
  </link>
  <link name="right_2">
    <collision>
      <origin xyz="0 0.017 0" rpy="0 0 0"/>
      <geometry><box size="0.012 0.026 0.02"/></geometry>
    </collision>
  </link>
  <joint name="left_1" type="revolute">
    <parent link="palm"/>
    <child link="left_1"/>
    <origin xyz="-0.034 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-0.5" upper="1.4" effort="10" velocity="10"/>
  </joint>
  <joint name="left_2" type="revolute">
    <parent link="left_1"/>
    <child link="left_2"/>
    <origin xyz="0 0.050 0" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-0.5" upper="1.4" effort="10" velocity="10"/>
  </joint>
  <joint name="right_1" type="revolute">
    <parent link="palm"/>
    <child link="right_1"/>
    <origin xyz="0.034 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.5" upper="1.4" effort="10" velocity="10"/>
  </joint>
  <joint name="right_2" type="revolute">
    <parent link="right_1"/>
    <child link="right_2"/>
    <origin xyz="0 0.050 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.5" upper="1.4" effort="10" velocity="10"/>
  </joint>
</robot>
