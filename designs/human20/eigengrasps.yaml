# Eigengrasps of human20 (format eigenhand-eigengrasps/1, README "Eigengrasp
# file"). The first two after the thesis' Table 3.1 for the human hand (the
# two dominant ones of Santello et al. 1998): 1 thumb rotation, thumb
# flexion, MCP flexion, index abduction; 2 thumb flexion, MCP extension, PIP
# flexion. 3-6 are ours, for subspaces of dimension up to 6 (Figure 4.4):
# finger spread, thumb opposition, distal curl, ulnar flexion. Origin: a
# relaxed, slightly flexed hand. Written by tools/hands/make_human20.py.
format: eigenhand-eigengrasps/1
design: human20
origin: {index_ab: 0, index_mcp: 0.3, index_pip: 0.3, index_dip: 0.2, middle_ab: 0, middle_mcp: 0.3, middle_pip: 0.3, middle_dip: 0.2, ring_ab: 0, ring_mcp: 0.3, ring_pip: 0.3, ring_dip: 0.2, little_ab: 0, little_mcp: 0.3, little_pip: 0.3, little_dip: 0.2, thumb_rot: 0, thumb_cmc: 0, thumb_mcp: 0.2, thumb_ip: 0.2}
eigengrasps:
  - name: thumb_rotation_mcp_flexion
    joints: {thumb_rot: 0.4, thumb_cmc: 0.6, thumb_mcp: 0.3, index_mcp: 1, middle_mcp: 1, ring_mcp: 1, little_mcp: 1, index_ab: 0.3}
    min: -0.3
    max: 1
  - name: mcp_extension_pip_flexion
    joints: {index_mcp: -1, middle_mcp: -1, ring_mcp: -1, little_mcp: -1, index_pip: 1, middle_pip: 1, ring_pip: 1, little_pip: 1, index_dip: 0.6, middle_dip: 0.6, ring_dip: 0.6, little_dip: 0.6, thumb_mcp: 0.6, thumb_ip: 0.8}
    min: -0.3
    max: 0.5
  - name: finger_spread
    joints: {index_ab: 1, middle_ab: 0.3, ring_ab: -0.5, little_ab: -1}
    min: -0.3
    max: 0.3
  - name: thumb_opposition
    joints: {thumb_rot: 1, thumb_cmc: 1}
    min: -0.4
    max: 0.6
  - name: distal_curl
    joints: {index_pip: 1, middle_pip: 1, ring_pip: 1, little_pip: 1, index_dip: 1, middle_dip: 1, ring_dip: 1, little_dip: 1}
    min: -0.3
    max: 0.9
  - name: ulnar_flexion
    joints: {index_mcp: -0.5, ring_mcp: 1, little_mcp: 1}
    min: -0.3
    max: 0.8
# Desired contacts (thesis Figure 4.1): the middle of the front face of every
# phalanx and of the thumb's metacarpal, and three on the palm, each with the
# face's outward normal (+z in the link frames at rest), in the link frames.
desired_contacts:
  - {link: palm, position: [0.02, 0.06, 0], normal: [0, 0, 1]}
  - {link: palm, position: [0, 0.06, 0], normal: [0, 0, 1]}
  - {link: palm, position: [-0.02, 0.06, 0], normal: [0, 0, 1]}
  - {link: index_1, position: [0, 0.02, 0.009], normal: [0, 0, 1]}
  - {link: index_2, position: [0, 0.012, 0.009], normal: [0, 0, 1]}
  - {link: index_3, position: [0, 0.0095, 0.009], normal: [0, 0, 1]}
  - {link: middle_1, position: [0, 0.0225, 0.009], normal: [0, 0, 1]}
  - {link: middle_2, position: [0, 0.014, 0.009], normal: [0, 0, 1]}
  - {link: middle_3, position: [0, 0.01, 0.009], normal: [0, 0, 1]}
  - {link: ring_1, position: [0, 0.021, 0.009], normal: [0, 0, 1]}
  - {link: ring_2, position: [0, 0.0135, 0.009], normal: [0, 0, 1]}
  - {link: ring_3, position: [0, 0.0095, 0.009], normal: [0, 0, 1]}
  - {link: little_1, position: [0, 0.0165, 0.009], normal: [0, 0, 1]}
  - {link: little_2, position: [0, 0.0095, 0.009], normal: [0, 0, 1]}
  - {link: little_3, position: [0, 0.0085, 0.009], normal: [0, 0, 1]}
  - {link: thumb_1, position: [0, 0.024, 0.01], normal: [0, 0, 1]}
  - {link: thumb_2, position: [0, 0.0185, 0.01], normal: [0, 0, 1]}
  - {link: thumb_3, position: [0, 0.015, 0.01], normal: [0, 0, 1]}
