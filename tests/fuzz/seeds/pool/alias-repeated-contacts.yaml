format: eigenhand-pool/1
design: gripper2f
friction_edges: 8
grasps:
  - id: a
    object: cylinder
    joints: {left_1: 0.3, left_2: 0.2, left_3: 0.1, right_1: 0.3, right_2: 0.2, right_3: 0.1}
    object_origin: [0.0, 0.09, 0.0]
    contacts: &cs [&c {link: right_3, position: [-0.006, 0.02, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: pcwf}, *c, *c, *c, *c, *c, *c, *c, *c, {link: left_3, position: [0.006, 0.02, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}]
  - id: a1
    object: cylinder
    joints: {left_1: 0.3, left_2: 0.2, left_3: 0.1, right_1: 0.3, right_2: 0.2, right_3: 0.1}
    object_origin: [0.0, 0.09, 0.0]
    contacts: *cs
  - id: a2
    object: cylinder
    joints: {left_1: 0.3, left_2: 0.2, left_3: 0.1, right_1: 0.3, right_2: 0.2, right_3: 0.1}
    object_origin: [0.0, 0.09, 0.0]
    contacts: *cs
  - id: a3
    object: cylinder
    joints: {left_1: 0.3, left_2: 0.2, left_3: 0.1, right_1: 0.3, right_2: 0.2, right_3: 0.1}
    object_origin: [0.0, 0.09, 0.0]
    contacts: *cs
  - id: a4
    object: cylinder
    joints: {left_1: 0.3, left_2: 0.2, left_3: 0.1, right_1: 0.3, right_2: 0.2, right_3: 0.1}
    object_origin: [0.0, 0.09, 0.0]
    contacts: *cs
  - id: a5
    object: cylinder
    joints: {left_1: 0.3, left_2: 0.2, left_3: 0.1, right_1: 0.3, right_2: 0.2, right_3: 0.1}
    object_origin: [0.0, 0.09, 0.0]
    contacts: *cs
  - id: a6
    object: cylinder
    joints: {left_1: 0.3, left_2: 0.2, left_3: 0.1, right_1: 0.3, right_2: 0.2, right_3: 0.1}
    object_origin: [0.0, 0.09, 0.0]
    contacts: *cs
  - id: a7
    object: cylinder
    joints: {left_1: 0.3, left_2: 0.2, left_3: 0.1, right_1: 0.3, right_2: 0.2, right_3: 0.1}
    object_origin: [0.0, 0.09, 0.0]
    contacts: *cs
  - id: a8
    object: cylinder
    joints: {left_1: 0.3, left_2: 0.2, left_3: 0.1, right_1: 0.3, right_2: 0.2, right_3: 0.1}
    object_origin: [0.0, 0.09, 0.0]
    contacts: *cs
  - id: a9
    object: cylinder
    joints: {left_1: 0.3, left_2: 0.2, left_3: 0.1, right_1: 0.3, right_2: 0.2, right_3: 0.1}
    object_origin: [0.0, 0.09, 0.0]
    contacts: *cs
  - id: a10
    object: cylinder
    joints: {left_1: 0.3, left_2: 0.2, left_3: 0.1, right_1: 0.3, right_2: 0.2, right_3: 0.1}
    object_origin: [0.0, 0.09, 0.0]
    contacts: *cs
  - id: a11
    object: cylinder
    joints: {left_1: 0.3, left_2: 0.2, left_3: 0.1, right_1: 0.3, right_2: 0.2, right_3: 0.1}
    object_origin: [0.0, 0.09, 0.0]
    contacts: *cs
