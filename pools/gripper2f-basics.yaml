# gripper2f-basics: the shipped hand-made grasp pool of designs/gripper2f.
# GENERATED FILE, do not edit by hand. Made by tools/pools/make_gripper2f_basics.py;
# regenerate with
#     /usr/bin/python3 tools/pools/make_gripper2f_basics.py
# (from the repository root; the script is deterministic). Check with
#     ./build/eigenhand analyze --pool pools/gripper2f-basics.yaml
# Positions and normals are in the frame of the contact's link; object_origin
# is the object's centre in the base frame. Objects are cylinders and boxes
# (circles / rectangles in the base x-y plane, extruded along z).
# Expected verdicts (tendon tension free, the default of `eigenhand analyze`),
# from the script's own independent check:
#   pinch-cyl-r025         stable
#   pinch-cyl-r030         stable
#   pinch-cyl-r040         stable
#   pinch-cyl-r050         stable
#   pinch-cyl-r060         stable
#   pinch-box-w144         stable
#   pinch-box-w160         stable
#   envelop-cyl-r040       stable
#   envelop-cyl-r045-lifted stable
#   envelop-cyl-r050-lifted stable
#   envelop-box-w081-h029  stable
#   envelop-box-w078-h025  stable
#   slip-low-friction      slip
#   unbalanced-offset      unbalanced
#   unbalanced-box-hook    unbalanced
format: eigenhand-pool/1
design: gripper2f
friction_edges: 8
grasps:
  # pinch-cyl-r025: fingertip pinch, theta_3 root-found for a horizontal pinch force; cylinder radius 0.025 m; expected stable
  - id: pinch-cyl-r025
    object: cyl-r025
    joints: {left_1: -0.1, left_2: 0.1, left_3: 0.2973032941183674, right_1: -0.1, right_2: 0.1, right_3: 0.2973032941183674}
    object_origin: [0.0, 0.0849276070425786, 0.0]
    contacts:
      - {link: left_3, position: [0.006, 0.014860605070371116, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_3, position: [-0.006, 0.014860605070371116, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
  # pinch-cyl-r030: fingertip pinch, theta_3 root-found for a horizontal pinch force; cylinder radius 0.03 m; expected stable
  - id: pinch-cyl-r030
    object: cyl-r030
    joints: {left_1: -0.15, left_2: 0.1, left_3: 0.3459514884307371, right_1: -0.15, right_2: 0.1, right_3: 0.3459514884307371}
    object_origin: [0.0, 0.0806174592668604, 0.0]
    contacts:
      - {link: left_3, position: [0.006, 0.01214396759410073, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.6, model: soft, torsion: 0.002}
      - {link: right_3, position: [-0.006, 0.01214396759410073, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.6, model: soft, torsion: 0.002}
  # pinch-cyl-r040: fingertip pinch, theta_3 root-found for a horizontal pinch force; cylinder radius 0.04 m; expected stable
  - id: pinch-cyl-r040
    object: cyl-r040
    joints: {left_1: -0.3, left_2: 0.1, left_3: 0.48333168145324795, right_1: -0.3, right_2: 0.1, right_3: 0.48333168145324795}
    object_origin: [0.0, 0.0837952265910663, 0.0]
    contacts:
      - {link: left_3, position: [0.006, 0.020037593041846515, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.7, model: pcwf}
      - {link: right_3, position: [-0.006, 0.020037593041846515, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.7, model: pcwf}
  # pinch-cyl-r050: fingertip pinch, theta_3 root-found for a horizontal pinch force; cylinder radius 0.05 m; expected stable
  - id: pinch-cyl-r050
    object: cyl-r050
    joints: {left_1: -0.45, left_2: 0.1, left_3: 0.6016538628921309, right_1: -0.45, right_2: 0.1, right_3: 0.6016538628921309}
    object_origin: [0.0, 0.08640189196134578, 0.0]
    contacts:
      - {link: left_3, position: [0.006, 0.027623527129045575, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.5, model: soft, torsion: 0.002}
      - {link: right_3, position: [-0.006, 0.027623527129045575, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.5, model: soft, torsion: 0.002}
  # pinch-cyl-r060: fingertip pinch, theta_3 root-found for a horizontal pinch force; cylinder radius 0.06 m; expected stable
  - id: pinch-cyl-r060
    object: cyl-r060
    joints: {left_1: -0.4, left_2: -0.05, left_3: 0.28074161708477235, right_1: -0.4, right_2: -0.05, right_3: 0.28074161708477235}
    object_origin: [0.0, 0.0961582339130911, 0.0]
    contacts:
      - {link: left_3, position: [0.006, 0.012356696874187573, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.5, model: soft, torsion: 0.002}
      - {link: right_3, position: [-0.006, 0.012356696874187573, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.5, model: soft, torsion: 0.002}
  # pinch-box-w144: fingertip pinch, face to face; contact height root-found for fy = 0; box 0.144 x 0.032 m (x by y); expected stable
  - id: pinch-box-w144
    object: box-w144
    joints: {left_1: -0.6585854943746121, left_2: 0.03, left_3: 0.6285854943746121, right_1: -0.6585854943746121, right_2: 0.03, right_3: 0.6285854943746121}
    object_origin: [0.0, 0.08398874985492966, 0.0]
    contacts:
      - {link: left_3, position: [0.006, 0.016997651896789027, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_3, position: [-0.006, 0.016997651896789027, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
  # pinch-box-w160: fingertip pinch, face to face; contact height root-found for fy = 0; box 0.16 x 0.032 m (x by y); expected stable
  - id: pinch-box-w160
    object: box-w160
    joints: {left_1: -0.8007039336947805, left_2: 0.05, left_3: 0.7507039336947805, right_1: -0.8007039336947805, right_2: 0.05, right_3: 0.7507039336947805}
    object_origin: [0.0, 0.0770964169914706, 0.0]
    contacts:
      - {link: left_3, position: [0.006, 0.015932662417312685, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: pcwf}
      - {link: right_3, position: [-0.006, 0.015932662417312685, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: pcwf}
  # envelop-cyl-r040: wrap on the palm: joints closed in turn from (-1.0, 0.0, 0.0) until each link touches; cylinder radius 0.04 m; expected stable
  - id: envelop-cyl-r040
    object: cyl-r040
    joints: {left_1: -0.5245793764209505, left_2: 0.8349827614684613, left_3: 0.8054316831613244, right_1: -0.5245793764209505, right_2: 0.8349827614684613, right_3: 0.8054316831613244}
    object_origin: [0.0, 0.04, 0.0]
    contacts:
      - {link: left_1, position: [0.006, 0.01959591794226543, 0.0], normal: [1.0, 0.0, 0.0], friction: 1.0, model: soft, torsion: 0.002}
      - {link: left_2, position: [0.006, 0.02040408205773455, 0.0], normal: [1.0, 0.0, 0.0], friction: 1.0, model: soft, torsion: 0.002}
      - {link: left_3, position: [0.006, 0.01959591794226546, 0.0], normal: [1.0, 0.0, 0.0], friction: 1.0, model: soft, torsion: 0.002}
      - {link: right_1, position: [-0.006, 0.01959591794226543, 0.0], normal: [-1.0, 0.0, 0.0], friction: 1.0, model: soft, torsion: 0.002}
      - {link: right_2, position: [-0.006, 0.02040408205773455, 0.0], normal: [-1.0, 0.0, 0.0], friction: 1.0, model: soft, torsion: 0.002}
      - {link: right_3, position: [-0.006, 0.01959591794226546, 0.0], normal: [-1.0, 0.0, 0.0], friction: 1.0, model: soft, torsion: 0.002}
      - {link: palm, position: [0.0, 0.0, 0.0], normal: [0.0, 1.0, 0.0], friction: 1.0, model: soft, torsion: 0.002}
  # envelop-cyl-r045-lifted: wrap 5 mm above the palm: joints closed in turn from (-1.0, 0.0, 0.0) until each link touches; cylinder radius 0.045 m; expected stable
  - id: envelop-cyl-r045-lifted
    object: cyl-r045
    joints: {left_1: -0.5242789457982644, left_2: 0.45226385358030985, left_3: 1.012195761452097, right_1: -0.5242789457982644, right_2: 0.45226385358030985, right_3: 1.012195761452097}
    object_origin: [0.0, 0.049999999999999996, 0.0]
    contacts:
      - {link: left_1, position: [0.006, 0.02826658805020514, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: left_2, position: [0.006, 0.01173341194979483, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: left_3, position: [0.006, 0.028266588050205183, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_1, position: [-0.006, 0.02826658805020514, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_2, position: [-0.006, 0.01173341194979483, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_3, position: [-0.006, 0.028266588050205183, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
  # envelop-cyl-r050-lifted: wrap 5 mm above the palm: joints closed in turn from (-1.0, 0.0, 0.0) until each link touches; cylinder radius 0.05 m; expected stable
  - id: envelop-cyl-r050-lifted
    object: cyl-r050
    joints: {left_1: -0.6065293241591889, left_2: 0.41914174074931676, left_3: 0.9298405619111563, right_1: -0.6065293241591889, right_2: 0.41914174074931676, right_3: 0.9298405619111563}
    object_origin: [0.0, 0.055, 0.0]
    contacts:
      - {link: left_1, position: [0.006, 0.028089143810376273, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: pcwf}
      - {link: left_2, position: [0.006, 0.011910856189623703, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: pcwf}
      - {link: left_3, position: [0.006, 0.028089143810376326, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: pcwf}
      - {link: right_1, position: [-0.006, 0.028089143810376273, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: pcwf}
      - {link: right_2, position: [-0.006, 0.011910856189623703, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: pcwf}
      - {link: right_3, position: [-0.006, 0.028089143810376326, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: pcwf}
  # envelop-box-w081-h029: box off the palm, corners on the proximal and middle faces; the distal link is free, theta_3 balances delta = 0.149998 N (the grasp balances for delta in [0.100692, 0.199304] N); box 0.0811111 x 0.0290936 m (x by y); expected stable
  - id: envelop-box-w081-h029
    object: box-w081-h029
    joints: {left_1: -0.5, left_2: 0.6, left_3: 0.9404393740235175, right_1: -0.5, right_2: 0.6, right_3: 0.9404393740235175}
    object_origin: [0.0, 0.04638356531659131, 0.0]
    contacts:
      - {link: left_1, position: [0.006, 0.033, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: left_2, position: [0.006, 0.026558733928573202, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_1, position: [-0.006, 0.033, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_2, position: [-0.006, 0.026558733928573202, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
  # envelop-box-w078-h025: box off the palm, corners on the proximal and middle faces; the distal link is free, theta_3 balances delta = 0.180838 N (the grasp balances for delta in [0.158589, 0.203088] N); box 0.0783281 x 0.0253298 m (x by y); expected stable
  - id: envelop-box-w078-h025
    object: box-w078-h025
    joints: {left_1: -0.6, left_2: 1.0, left_3: 1.1523083136935663, right_1: -0.6, right_2: 1.0, right_3: 1.1523083136935663}
    object_origin: [0.0, 0.036686132219781786, 0.0]
    contacts:
      - {link: left_1, position: [0.006, 0.025, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: pcwf}
      - {link: left_2, position: [0.006, 0.020274558151419955, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: pcwf}
      - {link: right_1, position: [-0.006, 0.025, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: pcwf}
      - {link: right_2, position: [-0.006, 0.020274558151419955, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: pcwf}
  # slip-low-friction: pinch with tilted normals and mu = 0.05; cylinder radius 0.035 m; expected slip
  - id: slip-low-friction
    object: cyl-r035
    joints: {left_1: -0.25, left_2: 0.1, left_3: 0.4378235829760102, right_1: -0.25, right_2: 0.1, right_3: 0.4378235829760102}
    object_origin: [0.0, 0.08882857788859964, 0.0]
    contacts:
      - {link: left_3, position: [0.006, 0.023110415409092554, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.05, model: soft, torsion: 0.002}
      - {link: right_3, position: [-0.006, 0.023110415409092554, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.05, model: soft, torsion: 0.002}
  # unbalanced-offset: pinch off the balance point (distal joints 0.03 rad past it): net y force; cylinder radius 0.04 m; expected unbalanced
  - id: unbalanced-offset
    object: cyl-r040
    joints: {left_1: -0.3, left_2: 0.1, left_3: 0.5133316814532479, right_1: -0.3, right_2: 0.1, right_3: 0.5133316814532479}
    object_origin: [0.0, 0.08177810801792976, 0.0]
    contacts:
      - {link: left_3, position: [0.006, 0.019489460851584352, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_3, position: [-0.006, 0.019489460851584352, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
  # unbalanced-box-hook: box hooked by the distal links, middle links flush with its sides; box 0.0716416 x 0.0318 m (x by y); expected unbalanced
  - id: unbalanced-box-hook
    object: box-w072-h032
    joints: {left_1: -0.3, left_2: 0.3, left_3: 1.2214519287784171, right_1: -0.3, right_2: 0.3, right_3: 1.2214519287784171}
    object_origin: [0.0, 0.05811345956502424, 0.0]
    contacts:
      - {link: left_2, position: [0.006, 0.0199, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.9, model: soft, torsion: 0.002}
      - {link: left_3, position: [0.006, 0.0042, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.9, model: soft, torsion: 0.002}
      - {link: right_2, position: [-0.006, 0.0199, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.9, model: soft, torsion: 0.002}
      - {link: right_3, position: [-0.006, 0.0042, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.9, model: soft, torsion: 0.002}
