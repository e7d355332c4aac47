# gripper2f: the thesis' two-finger gripper (§6.4.2), exactly as
# docs/conventions.md fixes it. Kinematics in gripper2f.urdf; this
# file adds springs, the tendon and the design parameters.
format: eigenhand-design/1
name: gripper2f
urdf: gripper2f.urdf
length_scale: 0.05        # rho, m: torque scale in wrench norms
stable_tolerance: 1.0e-6  # relative to the total normal force
grasp_force: 0.1          # N, total normal force per grasp in the design QP
contact_model: soft

parameters:
  # Geometry the tendon route depends on (fixed; the URDF uses the same values).
  r: {value: 0.004}       # joint radius, m
  d: {value: 0.032}       # link length, m
  w: {value: 0.06}        # palm width between the finger bases, m
  # Tendon offsets l_i toward the inner side (thesis Table 6.2), m; the ad-hoc
  # baseline l = 0.005 within the thesis' bounds.
  l_left_1: {value: 0.005, free: true, min: -0.005, max: 0.005}
  l_left_2: {value: 0.005, free: true, min: -0.005, max: 0.005}
  l_left_3: {value: 0.005, free: true, min: -0.005, max: 0.005}
  l_right_1: {value: 0.005, free: true, min: -0.005, max: 0.005}
  l_right_2: {value: 0.005, free: true, min: -0.005, max: 0.005}
  l_right_3: {value: 0.005, free: true, min: -0.005, max: 0.005}
  # Joint stiffnesses, N m/rad; ad-hoc baseline k = 0.001.
  k_left_1: {value: 0.001, free: true, min: 0.001, max: 0.002}
  k_left_2: {value: 0.001, free: true, min: 0.001, max: 0.002}
  k_left_3: {value: 0.001, free: true, min: 0.001, max: 0.002}
  k_right_1: {value: 0.001, free: true, min: 0.001, max: 0.002}
  k_right_2: {value: 0.001, free: true, min: 0.001, max: 0.002}
  k_right_3: {value: 0.001, free: true, min: 0.001, max: 0.002}

springs:
  left_1: {stiffness: k_left_1, rest: 0}
  left_2: {stiffness: k_left_2, rest: 0}
  left_3: {stiffness: k_left_3, rest: 0}
  right_1: {stiffness: k_right_1, rest: 0}
  right_2: {stiffness: k_right_2, rest: 0}
  right_3: {stiffness: k_right_3, rest: 0}

actuators:
  flexor: {force: 1.0}    # N; a pulley splits it so that each finger sees it

# At joint i the tendon leaves the proximal link at (l_i, -r) relative to the
# joint centre and enters the distal link at (l_i, r), on the inner side
# (+x on the left finger, -x on the right), which gives
# tau_i = delta (l_i cos(theta_i/2) + r sin(theta_i/2)). Within a link the
# tendon runs from its entry point to its exit point (constant length).
tendons:
  left_flexor:
    actuator: flexor
    ratio: 1.0
    points:
      - {link: palm,      position: ["-0.5*w + l_left_1", "-r", 0]}
      - {link: left_1, position: ["l_left_1", "r", 0]}
      - {link: left_1, position: ["l_left_2", "r + d", 0]}
      - {link: left_2, position: ["l_left_2", "r", 0]}
      - {link: left_2, position: ["l_left_3", "r + d", 0]}
      - {link: left_3, position: ["l_left_3", "r", 0]}
  right_flexor:
    actuator: flexor
    ratio: 1.0
    points:
      - {link: palm,      position: ["0.5*w - l_right_1", "-r", 0]}
      - {link: right_1, position: ["-l_right_1", "r", 0]}
      - {link: right_1, position: ["-l_right_2", "r + d", 0]}
      - {link: right_2, position: ["-l_right_2", "r", 0]}
      - {link: right_2, position: ["-l_right_3", "r + d", 0]}
      - {link: right_3, position: ["-l_right_3", "r", 0]}
