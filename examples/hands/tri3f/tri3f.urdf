<?xml version="1.0"?>
<!-- tri3f: a three-finger hand with pulley tendons, written from scratch in
     docs/tutorial-own-hand.md. Base frame = palm frame, the fingers point
     along +z (approach direction +z) and stand 120 degrees apart on a circle
     of radius 60 mm: finger fK at angle phi = 90 + 120 (K - 1) degrees about
     z. Each finger has two revolute joints about the tangent
     (sin phi, -cos phi, 0), so that a positive angle flexes it toward the z
     axis. Link frames have their origin at their joint centre and are
     parallel to the base frame at q = 0. Links are cylinders of radius 8 mm
     along z: proximal 60 mm from joint to joint, distal 40 mm to the tip. -->
<robot name="tri3f">
  <link name="palm">
    <collision>
      <origin xyz="0 0 -0.01" rpy="0 0 0"/>
      <geometry><cylinder radius="0.075" length="0.02"/></geometry>
    </collision>
  </link>
  <link name="f1_1">
    <collision>
      <origin xyz="0 0 0.030" rpy="0 0 0"/>
      <geometry><cylinder radius="0.008" length="0.044"/></geometry>
    </collision>
  </link>
  <link name="f1_2">
    <collision>
      <origin xyz="0 0 0.022" rpy="0 0 0"/>
      <geometry><cylinder radius="0.008" length="0.036"/></geometry>
    </collision>
  </link>
  <joint name="f1_1" type="revolute">
    <parent link="palm"/>
    <child link="f1_1"/>
    <origin xyz="0 0.06 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.6" upper="1.6" effort="10" velocity="10"/>
  </joint>
  <joint name="f1_2" type="revolute">
    <parent link="f1_1"/>
    <child link="f1_2"/>
    <origin xyz="0 0 0.060" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.6" effort="10" velocity="10"/>
  </joint>
  <link name="f2_1">
    <collision>
      <origin xyz="0 0 0.030" rpy="0 0 0"/>
      <geometry><cylinder radius="0.008" length="0.044"/></geometry>
    </collision>
  </link>
  <link name="f2_2">
    <collision>
      <origin xyz="0 0 0.022" rpy="0 0 0"/>
      <geometry><cylinder radius="0.008" length="0.036"/></geometry>
    </collision>
  </link>
  <joint name="f2_1" type="revolute">
    <parent link="palm"/>
    <child link="f2_1"/>
    <origin xyz="-0.051962 -0.03 0" rpy="0 0 0"/>
    <axis xyz="-0.5 0.866025 0"/>
    <limit lower="-0.6" upper="1.6" effort="10" velocity="10"/>
  </joint>
  <joint name="f2_2" type="revolute">
    <parent link="f2_1"/>
    <child link="f2_2"/>
    <origin xyz="0 0 0.060" rpy="0 0 0"/>
    <axis xyz="-0.5 0.866025 0"/>
    <limit lower="0" upper="1.6" effort="10" velocity="10"/>
  </joint>
  <link name="f3_1">
    <collision>
      <origin xyz="0 0 0.030" rpy="0 0 0"/>
      <geometry><cylinder radius="0.008" length="0.044"/></geometry>
    </collision>
  </link>
  <link name="f3_2">
    <collision>
      <origin xyz="0 0 0.022" rpy="0 0 0"/>
      <geometry><cylinder radius="0.008" length="0.036"/></geometry>
    </collision>
  </link>
  <joint name="f3_1" type="revolute">
    <parent link="palm"/>
    <child link="f3_1"/>
    <origin xyz="0.051962 -0.03 0" rpy="0 0 0"/>
    <axis xyz="-0.5 -0.866025 0"/>
    <limit lower="-0.6" upper="1.6" effort="10" velocity="10"/>
  </joint>
  <joint name="f3_2" type="revolute">
    <parent link="f3_1"/>
    <child link="f3_2"/>
    <origin xyz="0 0 0.060" rpy="0 0 0"/>
    <axis xyz="-0.5 -0.866025 0"/>
    <limit lower="0" upper="1.6" effort="10" velocity="10"/>
  </joint>
</robot>
