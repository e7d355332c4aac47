# sdm4f: the SDM (Harvard) hand of Dollar and Howe (2007), the hand of the
# thesis' sections 6.3 and 6.4.1. Kinematics in sdm4f.urdf; this file adds the
# compliant joints, the one actuator with its differential, and the two named
# design ratios. Where every number comes from: README.md.
format: eigenhand-design/1
name: sdm4f
urdf: sdm4f.urdf
length_scale: 0.05        # rho, m: about the size of the thesis' objects (glass, mug, ...)
stable_tolerance: 1.0e-6  # relative to the total normal force
grasp_force: 0.1          # N: contact torques ~0.1 N x 0.08 m match tendon torques 1 N x a_prox
contact_model: soft

parameters:
  # The two ratios of the thesis' section 6.4.1 sweep (torque ratio 0.2..1.0,
  # stiffness ratio 0.1..1.0; its best 0.6 and 0.3, the defaults here). Both
  # are free for the design QP: each enters one product with a fixed factor,
  # so the actuation stays linear in them. Sweep them by reloading with
  # overrides (load_design(path, {{"torque_ratio", v}, ...})).
  torque_ratio: {value: 0.6, free: true, min: 0.2, max: 1.0}     # distal / proximal moment arm
  stiffness_ratio: {value: 0.3, free: true, min: 0.1, max: 1.0}  # distal / proximal stiffness
  # Proximal moment arm (pulley radius), m, and proximal stiffness, N m/rad:
  # fixed factors of the distal values (folded in when the design loads).
  a_prox: {value: 0.008}
  k_prox: {value: 0.025}
  # Rest angles: proximal splayed 25 deg outward, distal pre-curved 45 deg
  # (README: why).
  rest_prox: {value: -0.436332}
  rest_dist: {value: 0.785398}
  # Proximal link length (proximal joint to distal joint), m: the URDF's
  # 0.0806 by default. It moves the kinematics, so it cannot be free for the
  # design QP; a sweep grid or a search (search: parameters: [l_prox]) varies it.
  l_prox: {value: 0.0806, min: 0.05, max: 0.12}
  # Tension of each finger's tendon, N (README: an estimate). Fixed: the
  # design QP fixes the tension; vary it by reloading (--set tendon_force=10).
  tendon_force: {value: 5.0}

links:  # each proximal link at length l_prox (stretched along its distal joint's origin)
  f1_1: {length: l_prox}
  f2_1: {length: l_prox}
  f3_1: {length: l_prox}
  f4_1: {length: l_prox}

springs:
  f1_1: {stiffness: k_prox, rest: rest_prox}
  f1_2: {stiffness: "k_prox*stiffness_ratio", rest: rest_dist}
  f2_1: {stiffness: k_prox, rest: rest_prox}
  f2_2: {stiffness: "k_prox*stiffness_ratio", rest: rest_dist}
  f3_1: {stiffness: k_prox, rest: rest_prox}
  f3_2: {stiffness: "k_prox*stiffness_ratio", rest: rest_dist}
  f4_1: {stiffness: k_prox, rest: rest_prox}
  f4_2: {stiffness: "k_prox*stiffness_ratio", rest: rest_dist}

actuators:
  flexor: {force: tendon_force}  # N, per finger: the differential gives each tendon this tension

# One flexor tendon per finger, all on the same actuator with ratio 1 (the
# differential: every finger sees the same tension delta). The tendon runs
# over the joints at constant moment arms (pulleys), so
# tau_proximal = delta a_prox and tau_distal = delta a_prox torque_ratio at
# any posture.
tendons:
  f1_flexor:
    actuator: flexor
    ratio: 1.0
    pulleys:
      - {joint: f1_1, radius: a_prox}
      - {joint: f1_2, radius: "a_prox*torque_ratio"}
  f2_flexor:
    actuator: flexor
    ratio: 1.0
    pulleys:
      - {joint: f2_1, radius: a_prox}
      - {joint: f2_2, radius: "a_prox*torque_ratio"}
  f3_flexor:
    actuator: flexor
    ratio: 1.0
    pulleys:
      - {joint: f3_1, radius: a_prox}
      - {joint: f3_2, radius: "a_prox*torque_ratio"}
  f4_flexor:
    actuator: flexor
    ratio: 1.0
    pulleys:
      - {joint: f4_1, radius: a_prox}
      - {joint: f4_2, radius: "a_prox*torque_ratio"}
