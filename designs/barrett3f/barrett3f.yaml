# barrett3f: a three-finger, four-DOF hand after the Barrett hand, the thesis'
# first planning hand (Table 3.1). Kinematics in barrett3f.urdf; this file adds
# a spring on every joint and one flexor tendon per finger over its proximal
# and distal joints (pulleys), each on its own actuator: the distal joint keeps
# closing when the proximal link is stopped (the breakaway). Written by
# tools/hands/make_barrett3f.py; numbers: README.md.
format: eigenhand-design/1
name: barrett3f
urdf: barrett3f.urdf
length_scale: 0.05
stable_tolerance: 1.0e-6
grasp_force: 1.0
contact_model: soft

springs:  # N m/rad; rest at zero (the planner rests them at its pre-grasp)
  f1_spread: {stiffness: 1, rest: 0}
  f1_prox: {stiffness: 0.04, rest: 0}
  f1_dist: {stiffness: 0.096, rest: 0}
  f2_spread: {stiffness: 1, rest: 0}
  f2_prox: {stiffness: 0.04, rest: 0}
  f2_dist: {stiffness: 0.096, rest: 0}
  f3_prox: {stiffness: 0.04, rest: 0}
  f3_dist: {stiffness: 0.096, rest: 0}

actuators:
  flexor_f1: {force: 10}  # N
  flexor_f2: {force: 10}  # N
  flexor_f3: {force: 10}  # N

tendons:  # each over its finger's proximal and distal joints at constant moment arms (m)
  f1_flexor:
    actuator: flexor_f1
    ratio: 1.0
    pulleys:
      - {joint: f1_prox, radius: 0.01}
      - {joint: f1_dist, radius: 0.008}
  f2_flexor:
    actuator: flexor_f2
    ratio: 1.0
    pulleys:
      - {joint: f2_prox, radius: 0.01}
      - {joint: f2_dist, radius: 0.008}
  f3_flexor:
    actuator: flexor_f3
    ratio: 1.0
    pulleys:
      - {joint: f3_prox, radius: 0.01}
      - {joint: f3_dist, radius: 0.008}
