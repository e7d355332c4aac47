# Planar objects for examples/hands/duo2f (format eigenhand-objects/1):
# cross-sections in the gripper's x-y plane, each with the placements the
# fingers close on (x, y: the centre in the base frame, m; on_palm: resting
# on the palm). The gripper: proximal joints 68 mm apart, inner faces 56 mm
# apart when open, fingers of a 50 mm and a 30 mm link.
format: eigenhand-objects/1
design: duo2f
defaults: {friction: 0.8, model: soft, torsion: 0.002}
objects:
  - name: pen        # 10 mm across
    shape: circle
    size: {radius: 0.005}
    placements:
      - {x: 0, y: 0.06}
      - {x: 0.004, y: 0.07}
  - name: marker     # 18 mm across
    shape: circle
    size: {radius: 0.009}
    placements:
      - {x: 0, y: 0.05}
      - {x: 0.004, y: 0.06}
      - {x: 0, y: 0.07}
  - name: eraser     # 20 x 12 mm block
    shape: rectangle
    size: {width: 0.02, height: 0.012}
    placements:
      - {x: 0, y: 0.05}
      - {x: 0.004, y: 0.06}
  - name: soap       # 40 x 25 mm bar with rounded corners
    shape: rounded_rectangle
    size: {width: 0.04, height: 0.025, corner_radius: 0.005}
    placements:
      - {x: 0, y: 0.05}
      - {x: 0.004, y: 0.06}
  - name: can        # 40 mm across
    shape: circle
    size: {radius: 0.02}
    placements:
      - {x: 0, y: 0.04}
      - {x: 0, y: 0.05}
      - {x: 0.004, y: 0.06}
  - name: jar        # 54 mm across
    shape: circle
    size: {radius: 0.027}
    placements:
      - {x: 0, on_palm: true}
      - {x: 0, y: 0.03}
      - {x: 0, y: 0.035}
      - {x: 0, y: 0.04}
  - name: bottle     # oval, 50 x 70 mm
    shape: ellipse
    size: {width: 0.05, height: 0.07}
    placements:
      - {x: 0, on_palm: true}
      - {x: 0, y: 0.04}
  - name: box        # 50 x 60 mm, 10 mm corner radius
    shape: rounded_rectangle
    size: {width: 0.05, height: 0.06, corner_radius: 0.01}
    placements:
      - {x: 0, y: 0.035}
