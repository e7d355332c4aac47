# duo2f: springs, the tendon and the design parameters of duo2f.urdf
# (docs/tutorial-own-hand.md builds it step by step).
format: eigenhand-design/1
name: duo2f
urdf: duo2f.urdf
length_scale: 0.04        # rho, m: about the size of the objects it holds
stable_tolerance: 1.0e-6  # relative to the total normal force
grasp_force: 0.1          # N, total normal force per grasp in the design QP
contact_model: soft

parameters:
  # Geometry of the tendon route (fixed; the URDF has the same numbers).
  r: {value: 0.004}    # joint radius: link bodies start 4 mm above their joint, m
  d1: {value: 0.042}   # proximal link body, m (joint to joint: 2 r + d1 = 50 mm)
  w: {value: 0.068}    # distance between the two proximal joints, m
  # Tendon offsets toward the inner side, the same for both fingers, m.
  l_1: {value: 0.004, free: true, min: -0.004, max: 0.004}
  l_2: {value: 0.004, free: true, min: -0.004, max: 0.004}
  # Joint stiffnesses, N m/rad.
  k_1: {value: 0.002, free: true, min: 0.001, max: 0.004}
  k_2: {value: 0.002, free: true, min: 0.001, max: 0.004}
  force: {value: 1.0}  # tendon tension, N

springs:
  left_1: {stiffness: k_1, rest: 0}
  left_2: {stiffness: k_2, rest: 0}
  right_1: {stiffness: k_1, rest: 0}
  right_2: {stiffness: k_2, rest: 0}

actuators:
  flexor: {force: force}  # a pulley at the base splits it: each finger sees it whole

# At joint i the tendon leaves the link below at (l_i, -r) from the joint
# centre and enters the link above at (l_i, r), on the inner side (+x on the
# left finger, -x on the right).
tendons:
  left_flexor:
    actuator: flexor
    ratio: 1.0
    points:
      - {link: palm,   position: ["-0.5*w + l_1", "-r", 0]}
      - {link: left_1, position: ["l_1", "r", 0]}
      - {link: left_1, position: ["l_2", "r + d1", 0]}
      - {link: left_2, position: ["l_2", "r", 0]}
  right_flexor:
    actuator: flexor
    ratio: 1.0
    points:
      - {link: palm,    position: ["0.5*w - l_1", "-r", 0]}
      - {link: right_1, position: ["-l_1", "r", 0]}
      - {link: right_1, position: ["-l_2", "r + d1", 0]}
      - {link: right_2, position: ["-l_2", "r", 0]}
