# tri3f: springs, pulley tendons and design parameters of tri3f.urdf
# (docs/tutorial-own-hand.md builds it step by step).
format: eigenhand-design/1
name: tri3f
urdf: tri3f.urdf
length_scale: 0.05        # rho, m
stable_tolerance: 1.0e-6  # relative to the total normal force
grasp_force: 0.1          # N, total normal force per grasp in the design QP
contact_model: soft

parameters:
  # Moment arms (pulley radii) at the proximal and distal joints, the same on
  # every finger, m, and the joint stiffnesses, N m/rad: the design's four unknowns.
  a_1: {value: 0.008, free: true, min: 0.004, max: 0.012}
  a_2: {value: 0.0048, free: true, min: 0.002, max: 0.010}
  k_1: {value: 0.025, free: true, min: 0.01, max: 0.05}
  k_2: {value: 0.0075, free: true, min: 0.003, max: 0.03}
  # Rest angles, rad: proximal joints splayed outward, distal pre-curved, so
  # that the fingers open wide and wrap (fixed).
  rest_1: {value: -0.4}
  rest_2: {value: 0.8}
  tension: {value: 5.0}  # N, every finger's tendon (a differential)

springs:
  f1_1: {stiffness: k_1, rest: rest_1}
  f1_2: {stiffness: k_2, rest: rest_2}
  f2_1: {stiffness: k_1, rest: rest_1}
  f2_2: {stiffness: k_2, rest: rest_2}
  f3_1: {stiffness: k_1, rest: rest_1}
  f3_2: {stiffness: k_2, rest: rest_2}

actuators:
  flexor: {force: tension}

tendons:
  f1_flexor:
    actuator: flexor
    pulleys:
      - {joint: f1_1, radius: a_1}
      - {joint: f1_2, radius: a_2}
  f2_flexor:
    actuator: flexor
    pulleys:
      - {joint: f2_1, radius: a_1}
      - {joint: f2_2, radius: a_2}
  f3_flexor:
    actuator: flexor
    pulleys:
      - {joint: f3_1, radius: a_1}
      - {joint: f3_2, radius: a_2}
