<?xml version="1.0"?>
<!-- gripper2f: the thesis' two-finger tendon gripper (thesis §6.4.2, Figure 6.5),
     geometry as fixed by docs/conventions.md. Planar: fingers in the
     base x-y plane, joints about z; left joints turn about -z, right about +z,
     so a positive angle is flexion toward the object on both fingers.
     r = 0.004 m joint radius, d = 0.032 m link length, palm width w = 0.06 m. -->
<robot name="gripper2f">
  <link name="palm">
    <collision>
      <origin xyz="0 -0.01 0" rpy="0 0 0"/>
      <geometry><box size="0.072 0.02 0.02"/></geometry>
    </collision>
  </link>
  <link name="left_1">
    <collision>
      <origin xyz="0 0.020 0" rpy="0 0 0"/>
      <geometry><box size="0.012 0.032 0.02"/></geometry>
    </collision>
  </link>
  <link name="left_2">
    <collision>
      <origin xyz="0 0.020 0" rpy="0 0 0"/>
      <geometry><box size="0.012 0.032 0.02"/></geometry>
    </collision>
  </link>
  <link name="left_3">
    <collision>
      <origin xyz="0 0.020 0" rpy="0 0 0"/>
      <geometry><box size="0.012 0.032 0.02"/></geometry>
    </collision>
  </link>
  <joint name="left_1" type="revolute">
    <parent link="palm"/>
    <child link="left_1"/>
    <origin xyz="-0.030 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-1.0" upper="1.3" effort="10" velocity="10"/>
  </joint>
  <joint name="left_2" type="revolute">
    <parent link="left_1"/>
    <child link="left_2"/>
    <origin xyz="0 0.040 0" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-1.0" upper="1.3" effort="10" velocity="10"/>
  </joint>
  <joint name="left_3" type="revolute">
    <parent link="left_2"/>
    <child link="left_3"/>
    <origin xyz="0 0.040 0" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-1.0" upper="1.3" effort="10" velocity="10"/>
  </joint>
  <link name="right_1">
    <collision>
      <origin xyz="0 0.020 0" rpy="0 0 0"/>
      <geometry><box size="0.012 0.032 0.02"/></geometry>
    </collision>
  </link>
  <link name="right_2">
    <collision>
      <origin xyz="0 0.020 0" rpy="0 0 0"/>
      <geometry><box size="0.012 0.032 0.02"/></geometry>
    </collision>
  </link>
  <link name="right_3">
    <collision>
      <origin xyz="0 0.020 0" rpy="0 0 0"/>
      <geometry><box size="0.012 0.032 0.02"/></geometry>
    </collision>
  </link>
  <joint name="right_1" type="revolute">
    <parent link="palm"/>
    <child link="right_1"/>
    <origin xyz="0.030 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.0" upper="1.3" effort="10" velocity="10"/>
  </joint>
  <joint name="right_2" type="revolute">
    <parent link="right_1"/>
    <child link="right_2"/>
    <origin xyz="0 0.040 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.0" upper="1.3" effort="10" velocity="10"/>
  </joint>
  <joint name="right_3" type="revolute">
    <parent link="right_2"/>
    <child link="right_3"/>
    <origin xyz="0 0.040 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.0" upper="1.3" effort="10" velocity="10"/>
  </joint>
</robot>
