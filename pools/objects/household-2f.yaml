# Planar household objects for designs/gripper2f (format eigenhand-objects/1, see
# lib/pool/planar_objects.hpp and pools/README.md): cross-sections in the gripper's
# x-y plane at real sizes, each with the placements the fingers close on. The gripper:
# finger bases 60 mm apart (inner faces 48 mm apart when open), fingers of three
# 40 mm links, joint limits -1.0..1.3 rad. Regenerate the pool with
#     build/eigenhand pool build-planar --design designs/gripper2f \
#         --objects pools/objects/household-2f.yaml -o pools/household-2f.yaml
# Lengths in metres, angles in radians. x, y: the object's centre in the base frame
# (the palm's top face is y = 0); on_palm: resting on it; start: the open posture
# (per finger joint, proximal first) the fingers close from, negative = opened wider.
format: eigenhand-objects/1
design: gripper2f
defaults: {friction: 0.8, model: soft, torsion: 0.002}
objects:
  - name: pencil    # hexagonal pencil, 7 mm across flats (regular hexagon, circumradius 4.04 mm)
    shape: polygon
    size: {vertices: [[0.00404, 0], [0.00202, 0.0035], [-0.00202, 0.0035], [-0.00404, 0], [-0.00202, -0.0035], [0.00202, -0.0035]]}
    placements:
      - {x: 0, y: 0.1}
      - {x: -0.007, y: 0.1}
      - {x: 0.009, y: 0.108, rotation: 0.4}
  - name: pen    # ballpoint pen, 10 mm across
    shape: circle
    size: {radius: 0.005}
    placements:
      - {x: 0, y: 0.092}
      - {x: 0.009, y: 0.108}
  - name: marker    # whiteboard marker, 18 mm across; the last placement curls the fingertips so far that the pinch is not form-closed (dropped)
    shape: circle
    size: {radius: 0.009}
    placements:
      - {x: 0, y: 0.092}
      - {x: 0.009, y: 0.108}
      - {x: 0, y: 0.095, start: [-0.3, 0.15, 0.3]}
      - {x: 0, y: 0.095, start: [-0.2, 0.1, 0.2]}
      - {x: 0, y: 0.095, start: [-0.5, 0.3, 0.5]}
      - {x: 0, y: 0.09, start: [-0.5, 0.3, 0.5]}
  - name: aa-battery    # AA cell, 14.5 mm across
    shape: circle
    size: {radius: 0.00725}
    placements:
      - {x: 0, y: 0.092}
      - {x: 0.009, y: 0.108}
      - {x: 0, y: 0.095, start: [-0.4, 0.3, 0.3]}
      - {x: 0.004, y: 0.092, start: [-0.2, 0.1, 0.2]}
  - name: cork    # wine cork, 23 mm across
    shape: circle
    size: {radius: 0.0115}
    placements:
      - {x: 0, y: 0.092}
      - {x: 0.009, y: 0.108}
      - {x: -0.005, y: 0.088, start: [-0.4, 0.3, 0.3]}
      - {x: 0, y: 0.095, start: [-0.5, 0.3, 0.5]}
  - name: usb-stick    # USB stick, 18 x 8 mm cross-section, 1 mm edge radius
    shape: rounded_rectangle
    size: {width: 0.018, height: 0.008, corner_radius: 0.001}
    placements:
      - {x: 0, y: 0.094}
      - {x: -0.006, y: 0.106, rotation: -0.5}
  - name: eraser    # pencil eraser, 22 x 12 mm
    shape: rectangle
    size: {width: 0.022, height: 0.012}
    placements:
      - {x: 0, y: 0.094}
      - {x: -0.006, y: 0.106, rotation: -0.5}
  - name: matchbox    # box of matches seen end-on, 36 x 14 mm
    shape: rectangle
    size: {width: 0.036, height: 0.014}
    placements:
      - {x: 0, y: 0.088}
      - {x: -0.004, y: 0.106, rotation: -0.1}
  - name: remote    # TV remote, 46 x 20 mm cross-section, 6 mm edge radius
    shape: rounded_rectangle
    size: {width: 0.046, height: 0.02, corner_radius: 0.006}
    placements:
      - {x: 0, y: 0.08}
      - {x: 0, y: 0.1, rotation: -0.05}
  - name: phone    # phone held edge-on by its top edge: 9 mm thick, 72 mm wide, 2 mm edge radius
    shape: rounded_rectangle
    size: {width: 0.009, height: 0.072, corner_radius: 0.002}
    placements:
      - {x: 0, y: 0.058}
      - {x: -0.006, y: 0.07, rotation: -0.15}
  - name: egg    # hen's egg, 43 x 57 mm
    shape: ellipse
    size: {width: 0.043, height: 0.057}
    placements:
      - {x: 0, y: 0.066}
      - {x: 0, y: 0.07, rotation: 0.3}
      - {x: 0.002, y: 0.07}
  - name: lemon    # lemon, 68 x 54 mm, lying or standing (rotation 1.5708); fingers opened to -0.5 rad
    shape: ellipse
    size: {width: 0.068, height: 0.054}
    placements:
      - {x: 0, y: 0.06, start: [-0.5, 0, 0]}
      - {x: 0.003, y: 0.065, rotation: 1.5708, start: [-0.5, 0, 0]}
      - {x: -0.004, y: 0.075, rotation: 1.5708, start: [-0.5, 0, 0]}
  - name: apple    # small apple, 60 mm across
    shape: circle
    size: {radius: 0.03}
    placements:
      - {x: 0, y: 0.055, start: [-0.4, 0, 0]}
      - {x: -0.005, y: 0.055, start: [-0.4, 0, 0]}
      - {x: 0.008, y: 0.075, start: [-0.4, 0, 0]}
  - name: soda-can    # 330 ml soda can, 66 mm across: held above the palm (resting on the palm the fingertips meet over it)
    shape: circle
    size: {radius: 0.033}
    placements:
      - {x: 0, y: 0.06, start: [-0.5, 0, 0]}
      - {x: -0.005, y: 0.06, start: [-0.5, 0, 0]}
      - {x: 0.008, y: 0.075, start: [-0.5, 0, 0]}
  - name: tape-roll    # roll of tape, 50 mm across
    shape: circle
    size: {radius: 0.025}
    placements:
      - {x: 0, y: 0.066, start: [-0.2, 0, 0]}
      - {x: 0.008, y: 0.07, start: [-0.2, 0, 0]}
  - name: golf-ball    # golf ball, 42.7 mm across: hard, so point contacts with friction 0.6
    shape: circle
    size: {radius: 0.02135}
    model: pcwf
    friction: 0.6
    placements:
      - {x: 0, y: 0.073, start: [-0.1, 0, 0]}
      - {x: 0.006, y: 0.07, start: [-0.1, 0, 0]}
  - name: mug    # mug body, 80 mm across (handle aside): resting on the palm or held above it
    shape: circle
    size: {radius: 0.04}
    placements:
      - {x: 0, on_palm: true, start: [-0.9, 0, 0]}
      - {x: -0.005, on_palm: true, start: [-0.9, 0, 0]}
      - {x: 0, y: 0.07, start: [-0.9, 0, 0]}
      - {x: 0.004, y: 0.07, start: [-0.9, 0, 0]}
      - {x: -0.003, on_palm: true, start: [-0.9, 0, 0]}
      - {x: -0.006, on_palm: true, start: [-1.0, 0, 0]}
  - name: orange    # orange, 76 mm across
    shape: circle
    size: {radius: 0.038}
    placements:
      - {x: 0.005, on_palm: true, start: [-0.9, 0, 0]}
      - {x: 0, y: 0.055, start: [-0.9, 0, 0]}
      - {x: 0.004, y: 0.065, start: [-0.9, 0, 0]}
      - {x: 0.007, on_palm: true, start: [-0.9, 0, 0]}
  - name: glue-stick    # glue stick standing on the palm, 28 x 95 mm, pinched at its cap
    shape: rounded_rectangle
    size: {width: 0.028, height: 0.095, corner_radius: 0.004}
    placements:
      - {x: 0, on_palm: true}
      - {x: -0.004, on_palm: true}
      - {x: 0.006, on_palm: true, rotation: -0.08}
  - name: spice-jar    # spice jar standing on the palm, 44 x 100 mm, 5 mm edge radius
    shape: rounded_rectangle
    size: {width: 0.044, height: 0.1, corner_radius: 0.005}
    placements:
      - {x: 0, on_palm: true}
      - {x: -0.001, on_palm: true, rotation: 0.02}
  - name: book    # paperback standing on its bottom edge, 25 mm thick, 110 mm tall, pinched at the top
    shape: rectangle
    size: {width: 0.025, height: 0.11}
    placements:
      - {x: 0, on_palm: true}
      - {x: 0.004, on_palm: true, rotation: 0.06}
      - {x: -0.006, on_palm: true, rotation: -0.04}
  - name: soap    # wet bar of soap, 60 x 25 mm, 9 mm edge radius, friction 0.05: the fingertip pinches are not form-closed (dropped), the envelopes are
    shape: rounded_rectangle
    size: {width: 0.06, height: 0.025, corner_radius: 0.009}
    friction: 0.05
    placements:
      - {x: 0, y: 0.07, start: [-0.3, 0, 0]}
      - {x: 0, y: 0.07, rotation: 0.2, start: [-0.3, 0, 0]}
      - {x: 0, y: 0.08, start: [-0.3, 0, 0]}
      - {x: 0, y: 0.09, start: [-0.3, 0, 0]}
      - {x: 0, y: 0.1, rotation: 0.2, start: [-0.3, 0, 0]}
      - {x: 0.003, y: 0.1, start: [-0.3, 0, 0]}
  - name: mango    # mango lying on the palm, 85 x 65 mm
    shape: ellipse
    size: {width: 0.085, height: 0.065}
    placements:
      - {x: 0, on_palm: true, start: [-0.9, 0, 0]}
      - {x: 0, on_palm: true, rotation: 0.1, start: [-0.9, 0, 0]}
      - {x: 0.002, on_palm: true, start: [-1.0, 0, 0]}
  - name: grapefruit    # grapefruit resting on the palm, 90 mm across
    shape: circle
    size: {radius: 0.045}
    placements:
      - {x: 0, on_palm: true, start: [-1.0, 0, 0]}
      - {x: -0.003, on_palm: true, start: [-1.0, 0, 0]}
