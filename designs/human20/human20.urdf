<?xml version="1.0"?>
<!-- human20: a twenty-DOF human-like hand (designs/human20/README.md), written by
     tools/hands/make_human20.py: do not edit by hand. Base frame = palm frame: front
     (volar) face z = 0, normal +z; fingers along +y from the wrist at y = 0; thumb on
     the +x side. Flexion positive toward +z, abduction positive toward the thumb.
     Each link frame has its origin at the joint at its base. -->
<robot name="human20">
  <link name="palm">
    <collision>
      <origin xyz="0 0.0475 -0.014" rpy="0 0 0"/>
      <geometry><box size="0.084 0.095 0.028"/></geometry>
    </collision>
  </link>
  <link name="index_0"/>
  <joint name="index_ab" type="revolute">
    <parent link="palm"/>
    <child link="index_0"/>
    <origin xyz="0.029 0.093 -0.009" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-0.4" upper="0.4" effort="10" velocity="10"/>
  </joint>
  <link name="index_1">
    <collision>
      <origin xyz="0 0.02 0" rpy="0 0 0"/>
      <geometry><box size="0.018 0.038 0.018"/></geometry>
    </collision>
  </link>
  <joint name="index_mcp" type="revolute">
    <parent link="index_0"/>
    <child link="index_1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.5" upper="1.6" effort="10" velocity="10"/>
  </joint>
  <link name="index_2">
    <collision>
      <origin xyz="0 0.012 0" rpy="0 0 0"/>
      <geometry><box size="0.018 0.022 0.018"/></geometry>
    </collision>
  </link>
  <joint name="index_pip" type="revolute">
    <parent link="index_1"/>
    <child link="index_2"/>
    <origin xyz="0 0.04 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.1" upper="1.9" effort="10" velocity="10"/>
  </joint>
  <link name="index_3">
    <collision>
      <origin xyz="0 0.01 0" rpy="0 0 0"/>
      <geometry><box size="0.018 0.018 0.018"/></geometry>
    </collision>
  </link>
  <joint name="index_dip" type="revolute">
    <parent link="index_2"/>
    <child link="index_3"/>
    <origin xyz="0 0.024 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.2" upper="1.4" effort="10" velocity="10"/>
  </joint>
  <link name="middle_0"/>
  <joint name="middle_ab" type="revolute">
    <parent link="palm"/>
    <child link="middle_0"/>
    <origin xyz="0.009 0.096 -0.009" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-0.4" upper="0.4" effort="10" velocity="10"/>
  </joint>
  <link name="middle_1">
    <collision>
      <origin xyz="0 0.0225 0" rpy="0 0 0"/>
      <geometry><box size="0.018 0.043 0.018"/></geometry>
    </collision>
  </link>
  <joint name="middle_mcp" type="revolute">
    <parent link="middle_0"/>
    <child link="middle_1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.5" upper="1.6" effort="10" velocity="10"/>
  </joint>
  <link name="middle_2">
    <collision>
      <origin xyz="0 0.014 0" rpy="0 0 0"/>
      <geometry><box size="0.018 0.026 0.018"/></geometry>
    </collision>
  </link>
  <joint name="middle_pip" type="revolute">
    <parent link="middle_1"/>
    <child link="middle_2"/>
    <origin xyz="0 0.045 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.1" upper="1.9" effort="10" velocity="10"/>
  </joint>
  <link name="middle_3">
    <collision>
      <origin xyz="0 0.0105 0" rpy="0 0 0"/>
      <geometry><box size="0.018 0.019 0.018"/></geometry>
    </collision>
  </link>
  <joint name="middle_dip" type="revolute">
    <parent link="middle_2"/>
    <child link="middle_3"/>
    <origin xyz="0 0.028 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.2" upper="1.4" effort="10" velocity="10"/>
  </joint>
  <link name="ring_0"/>
  <joint name="ring_ab" type="revolute">
    <parent link="palm"/>
    <child link="ring_0"/>
    <origin xyz="-0.011 0.093 -0.009" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-0.4" upper="0.4" effort="10" velocity="10"/>
  </joint>
  <link name="ring_1">
    <collision>
      <origin xyz="0 0.021 0" rpy="0 0 0"/>
      <geometry><box size="0.017 0.04 0.018"/></geometry>
    </collision>
  </link>
  <joint name="ring_mcp" type="revolute">
    <parent link="ring_0"/>
    <child link="ring_1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.5" upper="1.6" effort="10" velocity="10"/>
  </joint>
  <link name="ring_2">
    <collision>
      <origin xyz="0 0.0135 0" rpy="0 0 0"/>
      <geometry><box size="0.017 0.025 0.018"/></geometry>
    </collision>
  </link>
  <joint name="ring_pip" type="revolute">
    <parent link="ring_1"/>
    <child link="ring_2"/>
    <origin xyz="0 0.042 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.1" upper="1.9" effort="10" velocity="10"/>
  </joint>
  <link name="ring_3">
    <collision>
      <origin xyz="0 0.01 0" rpy="0 0 0"/>
      <geometry><box size="0.017 0.018 0.018"/></geometry>
    </collision>
  </link>
  <joint name="ring_dip" type="revolute">
    <parent link="ring_2"/>
    <child link="ring_3"/>
    <origin xyz="0 0.027 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.2" upper="1.4" effort="10" velocity="10"/>
  </joint>
  <link name="little_0"/>
  <joint name="little_ab" type="revolute">
    <parent link="palm"/>
    <child link="little_0"/>
    <origin xyz="-0.03 0.085 -0.009" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-0.4" upper="0.4" effort="10" velocity="10"/>
  </joint>
  <link name="little_1">
    <collision>
      <origin xyz="0 0.0165 0" rpy="0 0 0"/>
      <geometry><box size="0.015 0.031 0.018"/></geometry>
    </collision>
  </link>
  <joint name="little_mcp" type="revolute">
    <parent link="little_0"/>
    <child link="little_1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.5" upper="1.6" effort="10" velocity="10"/>
  </joint>
  <link name="little_2">
    <collision>
      <origin xyz="0 0.0095 0" rpy="0 0 0"/>
      <geometry><box size="0.015 0.017 0.018"/></geometry>
    </collision>
  </link>
  <joint name="little_pip" type="revolute">
    <parent link="little_1"/>
    <child link="little_2"/>
    <origin xyz="0 0.033 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.1" upper="1.9" effort="10" velocity="10"/>
  </joint>
  <link name="little_3">
    <collision>
      <origin xyz="0 0.009 0" rpy="0 0 0"/>
      <geometry><box size="0.015 0.016 0.018"/></geometry>
    </collision>
  </link>
  <joint name="little_dip" type="revolute">
    <parent link="little_2"/>
    <child link="little_3"/>
    <origin xyz="0 0.019 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.2" upper="1.4" effort="10" velocity="10"/>
  </joint>
  <link name="thumb_0"/>
  <joint name="thumb_rot" type="revolute">
    <parent link="palm"/>
    <child link="thumb_0"/>
    <origin xyz="0.034 0.02 -0.004" rpy="1.370796 0 3.141593"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.8" upper="0.8" effort="10" velocity="10"/>
  </joint>
  <link name="thumb_1">
    <collision>
      <origin xyz="0 0.024 0" rpy="0 0 0"/>
      <geometry><box size="0.02 0.046 0.02"/></geometry>
    </collision>
  </link>
  <joint name="thumb_cmc" type="revolute">
    <parent link="thumb_0"/>
    <child link="thumb_1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.6" upper="1.2" effort="10" velocity="10"/>
  </joint>
  <link name="thumb_2">
    <collision>
      <origin xyz="0 0.0185 0" rpy="0 0 0"/>
      <geometry><box size="0.02 0.035 0.02"/></geometry>
    </collision>
  </link>
  <joint name="thumb_mcp" type="revolute">
    <parent link="thumb_1"/>
    <child link="thumb_2"/>
    <origin xyz="0 0.048 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.1" upper="1" effort="10" velocity="10"/>
  </joint>
  <link name="thumb_3">
    <collision>
      <origin xyz="0 0.0155 0" rpy="0 0 0"/>
      <geometry><box size="0.02 0.029 0.02"/></geometry>
    </collision>
  </link>
  <joint name="thumb_ip" type="revolute">
    <parent link="thumb_2"/>
    <child link="thumb_3"/>
    <origin xyz="0 0.037 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.2" upper="1.3" effort="10" velocity="10"/>
  </joint>
</robot>
