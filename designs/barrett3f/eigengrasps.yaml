# Eigengrasps of barrett3f (format eigenhand-eigengrasps/1, README "Eigengrasp
# file"), after the thesis' Table 3.1 for the Barrett hand: 1 spread angle
# opening, 2 finger flexion. Origin: spread pi/4, proximal joints 0.3, distal
# 0.1. Written by tools/hands/make_barrett3f.py.
format: eigenhand-eigengrasps/1
design: barrett3f
origin: {f1_spread: 0.785398, f1_prox: 0.3, f1_dist: 0.1, f2_spread: 0.785398, f2_prox: 0.3, f2_dist: 0.1, f3_prox: 0.3, f3_dist: 0.1}
eigengrasps:
  - name: spread_opening
    joints: {f1_spread: 1, f2_spread: 1}
    min: -0.785398
    max: 0.785398
  - name: finger_flexion
    joints: {f1_prox: 1, f2_prox: 1, f3_prox: 1, f1_dist: 0.333333, f2_dist: 0.333333, f3_dist: 0.333333}
    min: -0.3
    max: 2
# Desired contacts (thesis Figure 4.1): the middle of every link's pad and
# three points on the palm's front face, each with the face's outward normal
# (+z in the link frames), in the link frames.
desired_contacts:
  - {link: palm, position: [0, -0.01, 0], normal: [0, 0, 1]}
  - {link: palm, position: [-0.02, 0.015, 0], normal: [0, 0, 1]}
  - {link: palm, position: [0.02, 0.015, 0], normal: [0, 0, 1]}
  - {link: f1_1, position: [0, 0.035, 0.01], normal: [0, 0, 1]}
  - {link: f1_2, position: [0, 0.029, 0.01], normal: [0, 0, 1]}
  - {link: f2_1, position: [0, 0.035, 0.01], normal: [0, 0, 1]}
  - {link: f2_2, position: [0, 0.029, 0.01], normal: [0, 0, 1]}
  - {link: f3_1, position: [0, 0.035, 0.01], normal: [0, 0, 1]}
  - {link: f3_2, position: [0, 0.029, 0.01], normal: [0, 0, 1]}
