# human20: a twenty-DOF human-like hand, the thesis' fourth planning hand
# (Table 3.1). Kinematics in human20.urdf; this file adds a spring on every
# joint and one flexor tendon per finger over its flexion joints (pulleys),
# each on its own actuator: closing flexes every finger until contact stops
# it. Written by tools/hands/make_human20.py; numbers: README.md.
format: eigenhand-design/1
name: human20
urdf: human20.urdf
length_scale: 0.05
stable_tolerance: 1.0e-6
grasp_force: 1.0
contact_model: soft

springs:  # N m/rad; rest at the flat hand (the planner rests them at its pre-grasp)
  index_ab: {stiffness: 0.2, rest: 0}
  index_mcp: {stiffness: 0.05, rest: 0}
  index_pip: {stiffness: 0.05, rest: 0}
  index_dip: {stiffness: 0.05, rest: 0}
  middle_ab: {stiffness: 0.2, rest: 0}
  middle_mcp: {stiffness: 0.05, rest: 0}
  middle_pip: {stiffness: 0.05, rest: 0}
  middle_dip: {stiffness: 0.05, rest: 0}
  ring_ab: {stiffness: 0.2, rest: 0}
  ring_mcp: {stiffness: 0.05, rest: 0}
  ring_pip: {stiffness: 0.05, rest: 0}
  ring_dip: {stiffness: 0.05, rest: 0}
  little_ab: {stiffness: 0.2, rest: 0}
  little_mcp: {stiffness: 0.05, rest: 0}
  little_pip: {stiffness: 0.05, rest: 0}
  little_dip: {stiffness: 0.05, rest: 0}
  thumb_rot: {stiffness: 0.2, rest: 0}
  thumb_cmc: {stiffness: 0.05, rest: 0}
  thumb_mcp: {stiffness: 0.05, rest: 0}
  thumb_ip: {stiffness: 0.05, rest: 0}

actuators:
  flexor_index: {force: 10}  # N
  flexor_middle: {force: 10}  # N
  flexor_ring: {force: 10}  # N
  flexor_little: {force: 10}  # N
  flexor_thumb: {force: 10}  # N

tendons:  # each over its finger's flexion joints at constant moment arms (m)
  index_flexor:
    actuator: flexor_index
    ratio: 1.0
    pulleys:
      - {joint: index_mcp, radius: 0.01}
      - {joint: index_pip, radius: 0.008}
      - {joint: index_dip, radius: 0.006}
  middle_flexor:
    actuator: flexor_middle
    ratio: 1.0
    pulleys:
      - {joint: middle_mcp, radius: 0.01}
      - {joint: middle_pip, radius: 0.008}
      - {joint: middle_dip, radius: 0.006}
  ring_flexor:
    actuator: flexor_ring
    ratio: 1.0
    pulleys:
      - {joint: ring_mcp, radius: 0.01}
      - {joint: ring_pip, radius: 0.008}
      - {joint: ring_dip, radius: 0.006}
  little_flexor:
    actuator: flexor_little
    ratio: 1.0
    pulleys:
      - {joint: little_mcp, radius: 0.01}
      - {joint: little_pip, radius: 0.008}
      - {joint: little_dip, radius: 0.006}
  thumb_flexor:
    actuator: flexor_thumb
    ratio: 1.0
    pulleys:
      - {joint: thumb_cmc, radius: 0.01}
      - {joint: thumb_mcp, radius: 0.008}
      - {joint: thumb_ip, radius: 0.006}
