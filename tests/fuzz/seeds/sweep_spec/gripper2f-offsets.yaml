# gripper2f over two tendon offsets, one axis a list, closing settings given.
format: eigenhand-sweep/1
design: ../designs/gripper2f
candidates: 6
objects:
  - {mesh: ../pools/objects/sphere.obj, name: ball, candidates: 4}
  - ../pools/objects/box.obj
  - {mesh: ../pools/objects/cylinder.obj}
grid:
  l_left_1: [-0.005, 0, 0.0025, 0.005]
  l_right_1: {from: -0.005, to: 0.005, step: 0.0025}
closing:
  contact_tolerance: 2.0e-4
  max_joint_step: 0.02
  unbalance_limit: 1.0e-3
  min_epsilon: 0
  friction: 0.5
  contact_model: pcwf
  torsion: 0.01
  friction_edges: 8
  gws_friction_edges: 6
  contact_patches: false
  max_steps: 400
margin: 0.02
output: ../sweep-gripper2f
