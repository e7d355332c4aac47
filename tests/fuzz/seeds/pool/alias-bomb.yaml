format: eigenhand-pool/1
design: gripper2f
friction_edges: 8
grasps:
  - id: bomb
    object: cylinder
    joints: {left_1: 0.3, left_2: 0.2, left_3: 0.1, right_1: 0.3, right_2: 0.2, right_3: 0.1}
    object_origin: [0.0, 0.09, 0.0]
    contacts: [&l0 [0.0, 0.0, 0.0], &l1 [*l0, *l0, *l0, *l0, *l0, *l0, *l0, *l0, *l0, *l0], &l2 [*l1, *l1, *l1, *l1, *l1, *l1, *l1, *l1, *l1, *l1], &l3 [*l2, *l2, *l2, *l2, *l2, *l2, *l2, *l2, *l2, *l2], &l4 [*l3, *l3, *l3, *l3, *l3, *l3, *l3, *l3, *l3, *l3], &l5 [*l4, *l4, *l4, *l4, *l4, *l4, *l4, *l4, *l4, *l4], &l6 [*l5, *l5, *l5, *l5, *l5, *l5, *l5, *l5, *l5, *l5], &l7 [*l6, *l6, *l6, *l6, *l6, *l6, *l6, *l6, *l6, *l6], &l8 [*l7, *l7, *l7, *l7, *l7, *l7, *l7, *l7, *l7, *l7]]
