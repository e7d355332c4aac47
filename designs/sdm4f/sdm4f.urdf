<?xml version="1.0"?>
<!-- sdm4f: the SDM (Harvard) hand of Dollar and Howe, as modelled in the
     thesis (section 6.3-6.4.1): four fingers of two compliant revolute joints,
     in two opposing pairs that close toward each other across the palm.
     Base frame = palm frame; the fingers point along +z (approach direction
     +z); a positive joint angle is flexion toward the hand's centre axis
     (the z axis). Fingers f1, f2 stand at x = -w/2 and turn about +y; f3, f4
     stand at x = +w/2 and turn about -y (the mirror images of f1, f2 in the
     plane x = 0); f1, f3 at y = -s/2 and f2, f4 at y = +s/2. Joint fN_1
     (proximal) is at the base of link fN_1, joint fN_2 (distal) at the base of
     link fN_2, L1 above it. Each link frame has its origin at its joint
     centre and is parallel to the base frame when all joints are at zero.
     Numbers and their sources: README.md.
     L1 = 0.0806 m, L2 = 0.0755 m, w = 0.120 m, s = 0.060 m. -->
<robot name="sdm4f">
  <link name="palm">
    <collision>
      <origin xyz="0 0 -0.0125" rpy="0 0 0"/>
      <geometry><box size="0.150 0.100 0.025"/></geometry>
    </collision>
  </link>
  <link name="f1_1">
    <collision>
      <origin xyz="0 0 0.04030" rpy="0 0 0"/>
      <geometry><box size="0.0160 0.0165 0.07060"/></geometry>
    </collision>
  </link>
  <joint name="f1_1" type="revolute">
    <parent link="palm"/>
    <child link="f1_1"/>
    <origin xyz="-0.060 -0.030 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.6" upper="1.6" effort="10" velocity="10"/>
  </joint>
  <link name="f1_2">
    <collision>
      <origin xyz="0 0 0.04025" rpy="0 0 0"/>
      <geometry><box size="0.0160 0.0165 0.07050"/></geometry>
    </collision>
  </link>
  <joint name="f1_2" type="revolute">
    <parent link="f1_1"/>
    <child link="f1_2"/>
    <origin xyz="0 0 0.0806" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="1.6" effort="10" velocity="10"/>
  </joint>
  <link name="f2_1">
    <collision>
      <origin xyz="0 0 0.04030" rpy="0 0 0"/>
      <geometry><box size="0.0160 0.0165 0.07060"/></geometry>
    </collision>
  </link>
  <joint name="f2_1" type="revolute">
    <parent link="palm"/>
    <child link="f2_1"/>
    <origin xyz="-0.060 0.030 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.6" upper="1.6" effort="10" velocity="10"/>
  </joint>
  <link name="f2_2">
    <collision>
      <origin xyz="0 0 0.04025" rpy="0 0 0"/>
      <geometry><box size="0.0160 0.0165 0.07050"/></geometry>
    </collision>
  </link>
  <joint name="f2_2" type="revolute">
    <parent link="f2_1"/>
    <child link="f2_2"/>
    <origin xyz="0 0 0.0806" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="1.6" effort="10" velocity="10"/>
  </joint>
  <link name="f3_1">
    <collision>
      <origin xyz="0 0 0.04030" rpy="0 0 0"/>
      <geometry><box size="0.0160 0.0165 0.07060"/></geometry>
    </collision>
  </link>
  <joint name="f3_1" type="revolute">
    <parent link="palm"/>
    <child link="f3_1"/>
    <origin xyz="0.060 -0.030 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.6" upper="1.6" effort="10" velocity="10"/>
  </joint>
  <link name="f3_2">
    <collision>
      <origin xyz="0 0 0.04025" rpy="0 0 0"/>
      <geometry><box size="0.0160 0.0165 0.07050"/></geometry>
    </collision>
  </link>
  <joint name="f3_2" type="revolute">
    <parent link="f3_1"/>
    <child link="f3_2"/>
    <origin xyz="0 0 0.0806" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="1.6" effort="10" velocity="10"/>
  </joint>
  <link name="f4_1">
    <collision>
      <origin xyz="0 0 0.04030" rpy="0 0 0"/>
      <geometry><box size="0.0160 0.0165 0.07060"/></geometry>
    </collision>
  </link>
  <joint name="f4_1" type="revolute">
    <parent link="palm"/>
    <child link="f4_1"/>
    <origin xyz="0.060 0.030 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.6" upper="1.6" effort="10" velocity="10"/>
  </joint>
  <link name="f4_2">
    <collision>
      <origin xyz="0 0 0.04025" rpy="0 0 0"/>
      <geometry><box size="0.0160 0.0165 0.07050"/></geometry>
    </collision>
  </link>
  <joint name="f4_2" type="revolute">
    <parent link="f4_1"/>
    <child link="f4_2"/>
    <origin xyz="0 0 0.0806" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="1.6" effort="10" velocity="10"/>
  </joint>
</robot>
