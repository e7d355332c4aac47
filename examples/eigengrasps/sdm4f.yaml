# Eigengrasps of sdm4f (format eigenhand-eigengrasps/1, README "Eigengrasp
# file"), defined after the thesis' Table 3.1 (the hand has no recorded
# postures): eigengrasp 1 flexes the four proximal joints together ("MCP
# flexion"), eigengrasp 2 the four distal joints ("PIP flexion"). Origin: the
# springs' rest (proximal 25 deg outward, distal 45 deg; designs/sdm4f).
# Kept here, beside the examples, while designs/sdm4f is someone else's to
# edit: pass it with `eigenhand plan --design designs/sdm4f --eigengrasps
# examples/eigengrasps/sdm4f.yaml`.
format: eigenhand-eigengrasps/1
design: sdm4f
origin: {f1_1: -0.436332, f1_2: 0.785398, f2_1: -0.436332, f2_2: 0.785398, f3_1: -0.436332, f3_2: 0.785398, f4_1: -0.436332, f4_2: 0.785398}
eigengrasps:
  - name: proximal
    joints: {f1_1: 1, f2_1: 1, f3_1: 1, f4_1: 1}
    min: -0.15
    max: 1.2
  - name: distal
    joints: {f1_2: 1, f2_2: 1, f3_2: 1, f4_2: 1}
    min: -0.78
    max: 0.8
# Desired contacts (thesis Figure 4.1): two per finger link on its inner face
# (x = +0.008 on f1, f2 and -0.008 on f3, f4; z a quarter and three quarters
# along the link's 0.0706 m box from z = 0.005), three on the palm's top
# face (z = 0), each with the face's outward normal, in the link frames.
desired_contacts:
  - {link: palm, position: [0, -0.025, 0], normal: [0, 0, 1]}
  - {link: palm, position: [0, 0, 0], normal: [0, 0, 1]}
  - {link: palm, position: [0, 0.025, 0], normal: [0, 0, 1]}
  - {link: f1_1, position: [0.008, 0, 0.023], normal: [1, 0, 0]}
  - {link: f1_1, position: [0.008, 0, 0.058], normal: [1, 0, 0]}
  - {link: f1_2, position: [0.008, 0, 0.023], normal: [1, 0, 0]}
  - {link: f1_2, position: [0.008, 0, 0.058], normal: [1, 0, 0]}
  - {link: f2_1, position: [0.008, 0, 0.023], normal: [1, 0, 0]}
  - {link: f2_1, position: [0.008, 0, 0.058], normal: [1, 0, 0]}
  - {link: f2_2, position: [0.008, 0, 0.023], normal: [1, 0, 0]}
  - {link: f2_2, position: [0.008, 0, 0.058], normal: [1, 0, 0]}
  - {link: f3_1, position: [-0.008, 0, 0.023], normal: [-1, 0, 0]}
  - {link: f3_1, position: [-0.008, 0, 0.058], normal: [-1, 0, 0]}
  - {link: f3_2, position: [-0.008, 0, 0.023], normal: [-1, 0, 0]}
  - {link: f3_2, position: [-0.008, 0, 0.058], normal: [-1, 0, 0]}
  - {link: f4_1, position: [-0.008, 0, 0.023], normal: [-1, 0, 0]}
  - {link: f4_1, position: [-0.008, 0, 0.058], normal: [-1, 0, 0]}
  - {link: f4_2, position: [-0.008, 0, 0.023], normal: [-1, 0, 0]}
  - {link: f4_2, position: [-0.008, 0, 0.058], normal: [-1, 0, 0]}
