# Eigengrasps of gripper2f (format eigenhand-eigengrasps/1, README "Eigengrasp
# file"), defined after the thesis' Table 3.1 (no recorded postures exist for
# this hand): eigengrasp 1 flexes every joint of both fingers together (the
# "finger flexion" / "MCP flexion" of the Barrett and human hands), eigengrasp
# 2 extends the proximal joints while it flexes the middle and distal ones
# (the "MCP extension, PIP flexion" of the human hand's second eigengrasp).
# Origin: the springs' rest (straight, parallel fingers). Postures that leave
# the joint limits [-1.0, 1.3] rad are illegal for the planner.
format: eigenhand-eigengrasps/1
design: gripper2f
origin: {left_1: 0, left_2: 0, left_3: 0, right_1: 0, right_2: 0, right_3: 0}
eigengrasps:
  - name: flexion
    joints: {left_1: 1, left_2: 1, left_3: 1, right_1: 1, right_2: 1, right_3: 1}
    min: -0.6
    max: 1.0
  - name: curl
    joints: {left_1: -1, left_2: 1, left_3: 1, right_1: -1, right_2: 1, right_3: 1}
    min: -0.5
    max: 0.5
# Desired contacts (thesis Figure 4.1): two per finger link on its inner face
# (x = +0.006 on the left finger, -0.006 on the right; y = r + d/4 and
# r + 3d/4 along the link), three on the palm's front face (y = 0), each with
# the face's outward normal; all in the link frames (conventions.md).
desired_contacts:
  - {link: palm, position: [-0.02, 0, 0], normal: [0, 1, 0]}
  - {link: palm, position: [0, 0, 0], normal: [0, 1, 0]}
  - {link: palm, position: [0.02, 0, 0], normal: [0, 1, 0]}
  - {link: left_1, position: [0.006, 0.012, 0], normal: [1, 0, 0]}
  - {link: left_1, position: [0.006, 0.028, 0], normal: [1, 0, 0]}
  - {link: left_2, position: [0.006, 0.012, 0], normal: [1, 0, 0]}
  - {link: left_2, position: [0.006, 0.028, 0], normal: [1, 0, 0]}
  - {link: left_3, position: [0.006, 0.012, 0], normal: [1, 0, 0]}
  - {link: left_3, position: [0.006, 0.028, 0], normal: [1, 0, 0]}
  - {link: right_1, position: [-0.006, 0.012, 0], normal: [-1, 0, 0]}
  - {link: right_1, position: [-0.006, 0.028, 0], normal: [-1, 0, 0]}
  - {link: right_2, position: [-0.006, 0.012, 0], normal: [-1, 0, 0]}
  - {link: right_2, position: [-0.006, 0.028, 0], normal: [-1, 0, 0]}
  - {link: right_3, position: [-0.006, 0.012, 0], normal: [-1, 0, 0]}
  - {link: right_3, position: [-0.006, 0.028, 0], normal: [-1, 0, 0]}
