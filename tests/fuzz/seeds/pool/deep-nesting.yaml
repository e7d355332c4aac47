format: eigenhand-pool/1
design: gripper2f
friction_edges: 8
grasps:
  - id: deep
    object: cylinder
    joints: {left_1: 0.3, left_2: 0.2, left_3: 0.1, right_1: 0.3, right_2: 0.2, right_3: 0.1}
    object_origin: [[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[0.0]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]
    contacts: [{link: left_3, position: [0.006, 0.02, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}]
