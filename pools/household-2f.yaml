# GENERATED FILE, do not edit by hand: made by
#     eigenhand pool build-planar --design designs/gripper2f --objects pools/objects/household-2f.yaml -o pools/household-2f.yaml
# from the planar objects in pools/objects/household-2f.yaml (deterministic: the same input gives the same bytes).
# Each grasp closes the fingers link by link on one placement (lib/pool/planar_builder.hpp);
# positions and normals are in the frame of the contact's link, object_origin is the object's
# centre in the base frame. 70 grasps, all form-closed (lib/analysis/form_closure.hpp).
format: eigenhand-pool/1
design: gripper2f
friction_edges: 8
grasps:
  # pencil-01: fingertip pinch, no palm contact, 2 contacts; form-closed (residual < 1e-12); placement pools/objects/household-2f.yaml:19
  - id: pencil-01
    object: pencil
    joints: {left_1: 0.19588565158098947, left_2: 0.0, left_3: 0.0, right_1: 0.19588565158098947, right_2: 0.0, right_3: 0.0}
    object_origin: [0.0, 0.1, 0.0]
    contacts:
      - {link: left_3, position: [0.006, 0.02314030056189951, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_3, position: [-0.006, 0.02314030056189951, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
  # pencil-02: fingertip pinch, no palm contact, 2 contacts; form-closed (residual < 1e-12); placement pools/objects/household-2f.yaml:20
  - id: pencil-02
    object: pencil
    joints: {left_1: 0.12839187228307142, left_2: 0.0, left_3: 0.0, right_1: 0.2613714156905191, right_2: 0.0, right_3: 0.0}
    object_origin: [-0.007, 0.1, 0.0]
    contacts:
      - {link: left_3, position: [0.006, 0.021604535331838773, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_3, position: [-0.006, 0.02512070014987269, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
  # pencil-03: fingertip pinch, no palm contact, 2 contacts; form-closed (residual < 1e-12); placement pools/objects/household-2f.yaml:21
  - id: pencil-03
    object: pencil
    joints: {left_1: 0.261576986944303, left_2: 0.0, left_3: 0.0, right_1: 0.10228894756920645, right_2: 0.0, right_3: 0.0}
    object_origin: [0.009, 0.108, 0.0]
    contacts:
      - {link: left_3, position: [0.006, 0.03593234200465492, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_3, position: [-0.006, 0.030764877071974665, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
  # pen-01: fingertip pinch, no palm contact, 2 contacts; form-closed (residual < 1e-12); placement pools/objects/household-2f.yaml:26
  - id: pen-01
    object: pen
    joints: {left_1: 0.20129423209559189, left_2: 0.0, left_3: 0.0, right_1: 0.20129423209559189, right_2: 0.0, right_3: 0.0}
    object_origin: [0.0, 0.092, 0.0]
    contacts:
      - {link: left_3, position: [0.006, 0.01614052215376428, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_3, position: [-0.006, 0.01614052215376428, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
  # pen-02: fingertip pinch, no palm contact, 2 contacts; form-closed (residual < 1e-12); placement pools/objects/household-2f.yaml:27
  - id: pen-02
    object: pen
    joints: {left_1: 0.2505945762908088, left_2: 0.0, left_3: 0.0, right_1: 0.09190135486796502, right_2: 0.0, right_3: 0.0}
    object_origin: [0.009, 0.108, 0.0]
    contacts:
      - {link: left_3, position: [0.006, 0.03429785649783329, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_3, position: [-0.006, 0.02947145746722795, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
  # marker-01: fingertip pinch, no palm contact, 2 contacts; form-closed (residual < 1e-12); placement pools/objects/household-2f.yaml:32
  - id: marker-01
    object: marker
    joints: {left_1: 0.159576820479706, left_2: 0.0, left_3: 0.0, right_1: 0.159576820479706, right_2: 0.0, right_3: 0.0}
    object_origin: [0.0, 0.092, 0.0]
    contacts:
      - {link: left_3, position: [0.006, 0.0155981171362687, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_3, position: [-0.006, 0.0155981171362687, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
  # marker-02: fingertip pinch, no palm contact, 2 contacts; form-closed (residual < 1e-12); placement pools/objects/household-2f.yaml:33
  - id: marker-02
    object: marker
    joints: {left_1: 0.21553195872344091, left_2: 0.0, left_3: 0.0, right_1: 0.05528662141598764, right_2: 0.0, right_3: 0.0}
    object_origin: [0.009, 0.108, 0.0]
    contacts:
      - {link: left_3, position: [0.006, 0.0338419957660553, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_3, position: [-0.006, 0.028995412747496632, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
  # marker-03: fingertip pinch, no palm contact, 2 contacts; form-closed (residual < 1e-12); placement pools/objects/household-2f.yaml:34
  - id: marker-03
    object: marker
    joints: {left_1: -0.000901470114476715, left_2: 0.15, left_3: 0.3, right_1: -0.000901470114476715, right_2: 0.15, right_3: 0.3}
    object_origin: [0.0, 0.095, 0.0]
    contacts:
      - {link: left_3, position: [0.006, 0.024372955542139516, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_3, position: [-0.006, 0.024372955542139516, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
  # marker-04: fingertip pinch, no palm contact, 2 contacts; form-closed (residual < 1e-12); placement pools/objects/household-2f.yaml:35
  - id: marker-04
    object: marker
    joints: {left_1: 0.053752767696045534, left_2: 0.1, left_3: 0.2, right_1: 0.053752767696045534, right_2: 0.1, right_3: 0.2}
    object_origin: [0.0, 0.095, 0.0]
    contacts:
      - {link: left_3, position: [0.006, 0.022094028394761735, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_3, position: [-0.006, 0.022094028394761735, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
  # marker-05: fingertip pinch, no palm contact, 2 contacts; form-closed (residual < 1e-12); placement pools/objects/household-2f.yaml:36
  - id: marker-05
    object: marker
    joints: {left_1: -0.15786808192823054, left_2: 0.3, left_3: 0.5, right_1: -0.15786808192823054, right_2: 0.3, right_3: 0.5}
    object_origin: [0.0, 0.095, 0.0]
    contacts:
      - {link: left_3, position: [0.006, 0.031073524320092936, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_3, position: [-0.006, 0.031073524320092936, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
  # aa-battery-01: fingertip pinch, no palm contact, 2 contacts; form-closed (residual < 1e-12); placement pools/objects/household-2f.yaml:42
  - id: aa-battery-01
    object: aa-battery
    joints: {left_1: 0.17785742163285628, left_2: 0.0, left_3: 0.0, right_1: 0.17785742163285628, right_2: 0.0, right_3: 0.0}
    object_origin: [0.0, 0.092, 0.0]
    contacts:
      - {link: left_3, position: [0.006, 0.01585633781862166, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_3, position: [-0.006, 0.01585633781862166, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
  # aa-battery-02: fingertip pinch, no palm contact, 2 contacts; form-closed (residual < 1e-12); placement pools/objects/household-2f.yaml:43
  - id: aa-battery-02
    object: aa-battery
    joints: {left_1: 0.2308892080867665, left_2: 0.0, left_3: 0.0, right_1: 0.07132533023785805, right_2: 0.0, right_3: 0.0}
    object_origin: [0.009, 0.108, 0.0]
    contacts:
      - {link: left_3, position: [0.006, 0.034058921176729345, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_3, position: [-0.006, 0.029221964366142408, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
  # aa-battery-03: fingertip pinch, no palm contact, 2 contacts; form-closed (residual < 1e-12); placement pools/objects/household-2f.yaml:44
  - id: aa-battery-03
    object: aa-battery
    joints: {left_1: -0.08012871522270121, left_2: 0.3, left_3: 0.3, right_1: -0.08012871522270121, right_2: 0.3, right_3: 0.3}
    object_origin: [0.0, 0.095, 0.0]
    contacts:
      - {link: left_3, position: [0.006, 0.026125066014250548, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_3, position: [-0.006, 0.026125066014250548, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
  # aa-battery-04: fingertip pinch, no palm contact, 2 contacts; form-closed (residual < 1e-12); placement pools/objects/household-2f.yaml:45
  - id: aa-battery-04
    object: aa-battery
    joints: {left_1: 0.12049704264476921, left_2: 0.1, left_3: 0.2, right_1: 0.04365217287652212, right_2: 0.1, right_3: 0.2}
    object_origin: [0.004, 0.092, 0.0]
    contacts:
      - {link: left_3, position: [0.006, 0.02044868780709039, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_3, position: [-0.006, 0.01796480377632342, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
  # cork-01: fingertip pinch, no palm contact, 2 contacts; form-closed (residual < 1e-12); placement pools/objects/household-2f.yaml:50
  - id: cork-01
    object: cork
    joints: {left_1: 0.1333687942167745, left_2: 0.0, left_3: 0.0, right_1: 0.1333687942167745, right_2: 0.0, right_3: 0.0}
    object_origin: [0.0, 0.092, 0.0]
    contacts:
      - {link: left_3, position: [0.006, 0.015172212331112319, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_3, position: [-0.006, 0.015172212331112319, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
  # cork-02: fingertip pinch, no palm contact, 2 contacts; form-closed (residual < 1e-12); placement pools/objects/household-2f.yaml:51
  - id: cork-02
    object: cork
    joints: {left_1: 0.19353805670514718, left_2: 0.0, left_3: 0.0, right_1: 0.03231153491046282, right_2: 0.0, right_3: 0.0}
    object_origin: [0.009, 0.108, 0.0]
    contacts:
      - {link: left_3, position: [0.006, 0.03348458045038035, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_3, position: [-0.006, 0.028622051168250017, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
  # cork-03: fingertip pinch, no palm contact, 2 contacts; form-closed (residual < 1e-12); placement pools/objects/household-2f.yaml:52
  - id: cork-03
    object: cork
    joints: {left_1: -0.13732693139649907, left_2: 0.3, left_3: 0.3, right_1: -0.041974409048445224, right_2: 0.3, right_3: 0.3}
    object_origin: [-0.005, 0.088, 0.0]
    contacts:
      - {link: left_3, position: [0.006, 0.01867956729909623, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_3, position: [-0.006, 0.02195664450231081, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
  # cork-04: fingertip pinch, no palm contact, 2 contacts; form-closed (residual < 1e-12); placement pools/objects/household-2f.yaml:53
  - id: cork-04
    object: cork
    joints: {left_1: -0.18433177819754898, left_2: 0.3, left_3: 0.5, right_1: -0.18433177819754898, right_2: 0.3, right_3: 0.5}
    object_origin: [0.0, 0.095, 0.0]
    contacts:
      - {link: left_3, position: [0.006, 0.031910388717950905, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_3, position: [-0.006, 0.031910388717950905, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
  # usb-stick-01: fingertip pinch, no palm contact, 2 contacts; form-closed (residual < 1e-12); placement pools/objects/household-2f.yaml:58
  - id: usb-stick-01
    object: usb-stick
    joints: {left_1: 0.15259520946722488, left_2: 0.0, left_3: 0.0, right_1: 0.15259520946722488, right_2: 0.0, right_3: 0.0}
    object_origin: [0.0, 0.094, 0.0]
    contacts:
      - {link: left_3, position: [0.006, 0.019216934038496652, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_3, position: [-0.006, 0.019216934038496652, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
  # usb-stick-02: fingertip pinch, no palm contact, 2 contacts; form-closed (residual < 1e-12); placement pools/objects/household-2f.yaml:59
  - id: usb-stick-02
    object: usb-stick
    joints: {left_1: 0.07929963025171315, left_2: 0.0, left_3: 0.0, right_1: 0.19234486756566932, right_2: 0.0, right_3: 0.0}
    object_origin: [-0.006, 0.106, 0.0]
    contacts:
      - {link: left_3, position: [0.006, 0.028096874250758706, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_3, position: [-0.006, 0.028129521056472047, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
  # eraser-01: fingertip pinch, no palm contact, 2 contacts; form-closed (residual < 1e-12); placement pools/objects/household-2f.yaml:64
  - id: eraser-01
    object: eraser
    joints: {left_1: 0.12878229092154658, left_2: 0.0, left_3: 0.0, right_1: 0.12878229092154658, right_2: 0.0, right_3: 0.0}
    object_origin: [0.0, 0.094, 0.0]
    contacts:
      - {link: left_3, position: [0.006, 0.02161200716450304, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_3, position: [-0.006, 0.02161200716450304, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
  # eraser-02: fingertip pinch, no palm contact, 2 contacts; form-closed (residual < 1e-12); placement pools/objects/household-2f.yaml:65
  - id: eraser-02
    object: eraser
    joints: {left_1: 0.05147954743076118, left_2: 0.0, left_3: 0.0, right_1: 0.16261877386271964, right_2: 0.0, right_3: 0.0}
    object_origin: [-0.006, 0.106, 0.0]
    contacts:
      - {link: left_3, position: [0.006, 0.026457959728257378, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_3, position: [-0.006, 0.02839329979756408, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
  # matchbox-01: fingertip pinch, no palm contact, 2 contacts; form-closed (residual < 1e-12); placement pools/objects/household-2f.yaml:70
  - id: matchbox-01
    object: matchbox
    joints: {left_1: 0.06294927288033073, left_2: 0.0, left_3: 0.0, right_1: 0.06294927288033073, right_2: 0.0, right_3: 0.0}
    object_origin: [0.0, 0.088, 0.0]
    contacts:
      - {link: left_3, position: [0.006, 0.015566730612696061, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_3, position: [-0.006, 0.015566730612696061, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
  # matchbox-02: fingertip pinch, no palm contact, 2 contacts; form-closed (residual < 1e-12); placement pools/objects/household-2f.yaml:71
  - id: matchbox-02
    object: matchbox
    joints: {left_1: 0.013789599007926884, left_2: 0.0, left_3: 0.0, right_1: 0.08408643605373806, right_2: 0.0, right_3: 0.0}
    object_origin: [-0.004, 0.106, 0.0]
    contacts:
      - {link: left_3, position: [0.006, 0.020924302694108318, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_3, position: [-0.006, 0.03206790824640017, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
  # remote-01: fingertip pinch, no palm contact, 2 contacts; form-closed (residual < 1e-12); placement pools/objects/household-2f.yaml:76
  - id: remote-01
    object: remote
    joints: {left_1: 0.011894095428287984, left_2: 0.0, left_3: 0.0, right_1: 0.011894095428287984, right_2: 0.0, right_3: 0.0}
    object_origin: [0.0, 0.08, 0.0]
    contacts:
      - {link: left_3, position: [0.006, 0.0041486779456409014, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_3, position: [-0.006, 0.0041486779456409014, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
  # remote-02: fingertip pinch, no palm contact, 2 contacts; form-closed (residual < 1e-12); placement pools/objects/household-2f.yaml:77
  - id: remote-02
    object: remote
    joints: {left_1: 0.008475362625904382, left_2: 0.0, left_3: 0.0, right_1: 0.00795897671300918, right_2: 0.0, right_3: 0.0}
    object_origin: [0.0, 0.1, 0.0]
    contacts:
      - {link: left_3, position: [0.006, 0.016959830347287284, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_3, position: [-0.006, 0.023244131874734467, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
  # phone-01: fingertip pinch, no palm contact, 2 contacts; form-closed (residual < 1e-12); placement pools/objects/household-2f.yaml:82
  - id: phone-01
    object: phone
    joints: {left_1: 0.20704847711976632, left_2: 0.0, left_3: 0.0, right_1: 0.20704847711976632, right_2: 0.0, right_3: 0.0}
    object_origin: [0.0, 0.058, 0.0]
    contacts:
      - {link: left_3, position: [0.006, 0.015688296045016013, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_3, position: [-0.006, 0.015688296045016013, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
  # phone-02: fingertip pinch, no palm contact, 2 contacts; form-closed (residual < 1e-12); placement pools/objects/household-2f.yaml:83
  - id: phone-02
    object: phone
    joints: {left_1: 0.17590374690853075, left_2: 0.0, left_3: 0.0, right_1: 0.19408876132220043, right_2: 0.0, right_3: 0.0}
    object_origin: [-0.006, 0.07, 0.0]
    contacts:
      - {link: left_3, position: [0.006, 0.027043608777847193, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_3, position: [-0.006, 0.026792760252203653, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
  # egg-01: envelope, no palm contact, 4 contacts; form-closed (residual < 1e-12); placement pools/objects/household-2f.yaml:88
  - id: egg-01
    object: egg
    joints: {left_1: 0.03739733342360707, left_2: 0.0, left_3: 0.5819107782412324, right_1: 0.03739733342360707, right_2: 0.0, right_3: 0.5819107782412324}
    object_origin: [0.0, 0.066, 0.0]
    contacts:
      - {link: left_2, position: [0.006, 0.027683416091807165, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: left_3, position: [0.006, 0.01119170957831728, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_2, position: [-0.006, 0.027683416091807165, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_3, position: [-0.006, 0.01119170957831728, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
  # egg-02: envelope, no palm contact, 4 contacts; form-closed (residual < 1e-12); placement pools/objects/household-2f.yaml:89
  - id: egg-02
    object: egg
    joints: {left_1: 0.02402382690552623, left_2: 0.0, left_3: 0.23921759573370238, right_1: 0.027232640809379524, right_2: 0.0, right_3: 0.6040056199496615}
    object_origin: [0.0, 0.07, 0.0]
    contacts:
      - {link: left_2, position: [0.006, 0.03543537245126118, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: left_3, position: [0.006, 0.004338089581173517, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_2, position: [-0.006, 0.026678987270561276, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_3, position: [-0.006, 0.01318700634495424, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
  # egg-03: envelope, no palm contact, 4 contacts; form-closed (residual < 1e-12); placement pools/objects/household-2f.yaml:90
  - id: egg-03
    object: egg
    joints: {left_1: 0.06296151673048739, left_2: 0.0, left_3: 0.3325861528813841, right_1: 0.007126853215508162, right_2: 0.0, right_3: 0.4494711418170485}
    object_origin: [0.002, 0.07, 0.0]
    contacts:
      - {link: left_2, position: [0.006, 0.032895457808350306, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: left_3, position: [0.006, 0.006796909524458753, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_2, position: [-0.006, 0.030313784868471076, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_3, position: [-0.006, 0.00913467115972674, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
  # lemon-01: envelope, no palm contact, 2 contacts; form-closed (residual < 1e-12); placement pools/objects/household-2f.yaml:95
  - id: lemon-01
    object: lemon
    joints: {left_1: -0.17180450995266414, left_2: 0.0, left_3: 1.3, right_1: -0.17180450995266414, right_2: 0.0, right_3: 1.3}
    stops: {left_3: upper, right_3: upper}
    object_origin: [0.0, 0.06, 0.0]
    contacts:
      - {link: left_2, position: [0.006, 0.016114821948705685, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_2, position: [-0.006, 0.016114821948705685, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
  # lemon-02: envelope, no palm contact, 4 contacts; form-closed (residual < 1e-12); placement pools/objects/household-2f.yaml:96
  - id: lemon-02
    object: lemon
    joints: {left_1: -1.862214937808915e-12, left_2: 0.0, left_3: 0.6217550450759014, right_1: -0.09544672504253651, right_2: 0.0, right_3: 0.7846865288671113}
    object_origin: [0.003, 0.065, 0.0]
    contacts:
      - {link: left_2, position: [0.006, 0.02500005809096758, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: left_3, position: [0.006, 0.013867346742189118, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_2, position: [-0.006, 0.02063459368613294, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_3, position: [-0.006, 0.017703213374233015, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
  # lemon-03: envelope, no palm contact, 4 contacts; form-closed (residual < 1e-12); placement pools/objects/household-2f.yaml:97
  - id: lemon-03
    object: lemon
    joints: {left_1: -0.09604696212802045, left_2: 0.0, left_3: 0.38080517367366723, right_1: 0.013275209523737863, right_2: 0.0, right_3: 0.1785222202595325}
    object_origin: [-0.004, 0.075, 0.0]
    contacts:
      - {link: left_2, position: [0.006, 0.030655410143795737, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: left_3, position: [0.006, 0.009183183041356815, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_2, position: [-0.006, 0.035654586714849223, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_3, position: [-0.006, 0.004305715580521003, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
  # apple-01: envelope, no palm contact, 2 contacts; form-closed (residual < 1e-12); placement pools/objects/household-2f.yaml:102
  - id: apple-01
    object: apple
    joints: {left_1: -0.11279616565164155, left_2: 0.0, left_3: 1.3, right_1: -0.11279616565164155, right_2: 0.0, right_3: 1.3}
    stops: {left_3: upper, right_3: upper}
    object_origin: [0.0, 0.055, 0.0]
    contacts:
      - {link: left_2, position: [0.006, 0.011273774973175539, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_2, position: [-0.006, 0.011273774973175539, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
  # apple-02: envelope, no palm contact, 3 contacts; form-closed (residual < 1e-12); placement pools/objects/household-2f.yaml:103
  - id: apple-02
    object: apple
    joints: {left_1: -0.21172881854232384, left_2: 0.0, left_3: 1.3, right_1: -0.018289265757426305, right_2: 0.0, right_3: 1.238105836839416}
    stops: {left_3: upper}
    object_origin: [-0.005, 0.055, 0.0]
    contacts:
      - {link: left_2, position: [0.006, 0.008518037882821189, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_2, position: [-0.006, 0.014350712966783356, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_3, position: [-0.006, 0.02564928703325217, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
  # apple-03: envelope, no palm contact, 4 contacts; form-closed (residual < 1e-12); placement pools/objects/household-2f.yaml:104
  - id: apple-03
    object: apple
    joints: {left_1: 0.026491980075836516, left_2: 0.0, left_3: 0.22239763712510485, right_1: -0.193333873009309, right_2: 0.0, right_3: 0.5739419441437352}
    object_origin: [0.008, 0.075, 0.0]
    contacts:
      - {link: left_2, position: [0.006, 0.0359802605944271, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: left_3, position: [0.006, 0.004019739405912095, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_2, position: [-0.006, 0.02937578828380769, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_3, position: [-0.006, 0.010624211716186098, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
  # soda-can-01: envelope, no palm contact, 4 contacts; form-closed (residual < 1e-12); placement pools/objects/household-2f.yaml:109
  - id: soda-can-01
    object: soda-can
    joints: {left_1: -0.15677329548262028, left_2: 0.0, left_3: 1.1552641361886642, right_1: -0.15677329548262028, right_2: 0.0, right_3: 1.1552641361886642}
    object_origin: [0.0, 0.06, 0.0]
    contacts:
      - {link: left_2, position: [0.006, 0.014580216195963744, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: left_3, position: [0.006, 0.0254197838040645, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_2, position: [-0.006, 0.014580216195963744, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_3, position: [-0.006, 0.0254197838040645, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
  # soda-can-02: envelope, no palm contact, 4 contacts; form-closed (residual < 1e-12); placement pools/objects/household-2f.yaml:110
  - id: soda-can-02
    object: soda-can
    joints: {left_1: -0.24870998909417513, left_2: 0.0, left_3: 1.245341577515007, right_1: -0.0680701511921357, right_2: 0.0, right_3: 1.0473093956159438}
    object_origin: [-0.005, 0.06, 0.0]
    contacts:
      - {link: left_2, position: [0.006, 0.011999999999974559, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: left_3, position: [0.006, 0.028000000000058034, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_2, position: [-0.006, 0.017480431452796125, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_3, position: [-0.006, 0.022519568547191678, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
  # soda-can-03: envelope, no palm contact, 4 contacts; form-closed (residual < 1e-12); placement pools/objects/household-2f.yaml:111
  - id: soda-can-03
    object: soda-can
    joints: {left_1: -0.013379078396595584, left_2: 0.0, left_3: 0.28096277748700255, right_1: -0.23708719563204772, right_2: 0.0, right_3: 0.609398865738884}
    object_origin: [0.008, 0.075, 0.0]
    contacts:
      - {link: left_2, position: [0.006, 0.034484897798111085, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: left_3, position: [0.006, 0.005515102202330743, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_2, position: [-0.006, 0.027734776887477153, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_3, position: [-0.006, 0.012265223112657576, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
  # tape-roll-01: envelope, no palm contact, 4 contacts; form-closed (residual < 1e-12); placement pools/objects/household-2f.yaml:116
  - id: tape-roll-01
    object: tape-roll
    joints: {left_1: -0.015204641132615354, left_2: 0.0, left_3: 0.8730998191153638, right_1: -0.015204641132615354, right_2: 0.0, right_3: 0.8730998191153638}
    object_origin: [0.0, 0.066, 0.0]
    contacts:
      - {link: left_2, position: [0.006, 0.02553624951122436, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: left_3, position: [0.006, 0.014463750488842367, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_2, position: [-0.006, 0.02553624951122436, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_3, position: [-0.006, 0.014463750488842367, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
  # tape-roll-02: envelope, no palm contact, 4 contacts; form-closed (residual < 1e-12); placement pools/objects/household-2f.yaml:117
  - id: tape-roll-02
    object: tape-roll
    joints: {left_1: 0.09757268187217438, left_2: 0.0, left_3: 0.4214594885716219, right_1: -0.13167211489379396, right_2: 0.0, right_3: 0.8211281029069801}
    object_origin: [0.008, 0.07, 0.0]
    contacts:
      - {link: left_2, position: [0.006, 0.033368930754085126, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: left_3, position: [0.006, 0.006631069246071297, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_2, position: [-0.006, 0.026505638858653917, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_3, position: [-0.006, 0.01349436114140583, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
  # golf-ball-01: envelope, no palm contact, 4 contacts; form-closed (residual < 1e-12); placement pools/objects/household-2f.yaml:124
  - id: golf-ball-01
    object: golf-ball
    joints: {left_1: 0.03604227450862535, left_2: 0.0, left_3: 0.4295681976592171, right_1: 0.03604227450862535, right_2: 0.0, right_3: 0.4295681976592171}
    object_origin: [0.0, 0.073, 0.0]
    contacts:
      - {link: left_2, position: [0.006, 0.034033624117691945, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.6, model: pcwf}
      - {link: left_3, position: [0.006, 0.005966375882308606, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.6, model: pcwf}
      - {link: right_2, position: [-0.006, 0.034033624117691945, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.6, model: pcwf}
      - {link: right_3, position: [-0.006, 0.005966375882308606, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.6, model: pcwf}
  # golf-ball-02: envelope, no palm contact, 4 contacts; form-closed (residual < 1e-12); placement pools/objects/household-2f.yaml:125
  - id: golf-ball-02
    object: golf-ball
    joints: {left_1: 0.12015250826627034, left_2: 0.0, left_3: 0.44512232506647736, right_1: -0.04827532965503628, right_2: 0.0, right_3: 0.7798347164848825}
    object_origin: [0.006, 0.07, 0.0]
    contacts:
      - {link: left_2, position: [0.006, 0.033810415931607864, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.6, model: pcwf}
      - {link: left_3, position: [0.006, 0.006189584068625612, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.6, model: pcwf}
      - {link: right_2, position: [-0.006, 0.028760290138998525, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.6, model: pcwf}
      - {link: right_3, position: [-0.006, 0.011239709861033634, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.6, model: pcwf}
  # mug-01: envelope, palm contact, 7 contacts; form-closed (residual < 1e-12); placement pools/objects/household-2f.yaml:130
  - id: mug-01
    object: mug
    joints: {left_1: -0.5245793764218684, left_2: 0.8349827614696703, left_3: 0.8054316831603652, right_1: -0.5245793764218684, right_2: 0.8349827614696703, right_3: 0.8054316831603652}
    object_origin: [0.0, 0.04, 0.0]
    contacts:
      - {link: palm, position: [0.0, 0.0, 0.0], normal: [0.0, 1.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: left_1, position: [0.006, 0.01959591794222321, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: left_2, position: [0.006, 0.02040408205777516, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: left_3, position: [0.006, 0.01959591794226297, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_1, position: [-0.006, 0.01959591794222321, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_2, position: [-0.006, 0.02040408205777516, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_3, position: [-0.006, 0.01959591794226297, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
  # mug-02: envelope, palm contact, 7 contacts; form-closed (residual < 1e-12); placement pools/objects/household-2f.yaml:131
  - id: mug-02
    object: mug
    joints: {left_1: -0.789014768837951, left_2: 1.1423138950532312, left_3: 0.4463644852284345, right_1: -0.3272442343831058, right_2: 0.565835906632245, right_3: 1.0494441855791963}
    object_origin: [-0.005, 0.04, 0.0]
    contacts:
      - {link: palm, position: [-0.005, 0.0, 0.0], normal: [0.0, 1.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: left_1, position: [0.006, 0.0104403065088718, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: left_2, position: [0.006, 0.029559693491112, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: left_3, position: [0.006, 0.010440306508938423, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_1, position: [-0.006, 0.026627053911354684, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_2, position: [-0.006, 0.013372946088689611, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_3, position: [-0.006, 0.026627053911313293, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
  # mug-03: envelope, no palm contact, 4 contacts; form-closed (residual < 1e-12); placement pools/objects/household-2f.yaml:132
  - id: mug-03
    object: mug
    joints: {left_1: -0.2436307882042596, left_2: 0.0, left_3: 0.7946659146118914, right_1: -0.2436307882042596, right_2: 0.0, right_3: 0.7946659146118914}
    object_origin: [0.0, 0.07, 0.0]
    contacts:
      - {link: left_2, position: [0.006, 0.020695963621946836, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: left_3, position: [0.006, 0.019304036378108687, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_2, position: [-0.006, 0.020695963621946836, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_3, position: [-0.006, 0.019304036378108687, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
  # mug-04: envelope, no palm contact, 4 contacts; form-closed (residual < 1e-12); placement pools/objects/household-2f.yaml:133
  - id: mug-04
    object: mug
    joints: {left_1: -0.18027469698246512, left_2: 0.0, left_3: 0.716801014131867, right_1: -0.30804723392054373, right_2: 0.0, right_3: 0.8629317573457964}
    object_origin: [0.004, 0.07, 0.0]
    contacts:
      - {link: left_2, position: [0.006, 0.022769419305896967, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: left_3, position: [0.006, 0.01723058069407815, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_2, position: [-0.006, 0.018821764679381403, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_3, position: [-0.006, 0.02117823532068952, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
  # mug-05: envelope, palm contact, 7 contacts; form-closed (residual < 1e-12); placement pools/objects/household-2f.yaml:134
  - id: mug-05
    object: mug
    joints: {left_1: -0.6698201239565384, left_2: 1.0092040163343783, left_3: 0.6144530722554779, right_1: -0.4011789718596261, right_2: 0.6718999285530304, right_3: 0.9596346204029401}
    object_origin: [-0.003, 0.04, 0.0]
    contacts:
      - {link: palm, position: [-0.003, 0.0, 0.0], normal: [0.0, 1.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: left_1, position: [0.006, 0.014594519519307169, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: left_2, position: [0.006, 0.025405480480687095, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: left_3, position: [0.006, 0.014594519519318283, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_1, position: [-0.006, 0.023937418407151214, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_2, position: [-0.006, 0.016062581592864843, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_3, position: [-0.006, 0.02393741840713812, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
  # mug-06: envelope, palm contact, 7 contacts; form-closed (residual < 1e-12); placement pools/objects/household-2f.yaml:135
  - id: mug-06
    object: mug
    joints: {left_1: -0.8635512981079518, left_2: 1.2230277529675524, left_3: 0.33365105683263413, right_1: -0.29232762133981977, right_2: 0.5132751040533188, right_3: 1.0913072073357188}
    object_origin: [-0.006, 0.04, 0.0]
    contacts:
      - {link: palm, position: [-0.006, 0.0, 0.0], normal: [0.0, 1.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: left_1, position: [0.006, 0.00774596669240729, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: left_2, position: [0.006, 0.032254033307591135, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: left_3, position: [0.006, 0.007745966692402137, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_1, position: [-0.006, 0.027928480087503788, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_2, position: [-0.006, 0.012071519912534807, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_3, position: [-0.006, 0.027928480087447204, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
  # orange-01: envelope, palm contact, 7 contacts; form-closed (residual < 1e-12); placement pools/objects/household-2f.yaml:140
  - id: orange-01
    object: orange
    joints: {left_1: -0.2748645959831768, left_2: 0.5714690487245102, left_3: 1.1032126920074232, right_1: -0.7325536714717745, right_2: 1.1485087047396236, right_3: 0.5126750743687156}
    object_origin: [0.005, 0.038, 0.0]
    contacts:
      - {link: palm, position: [0.005, 0.0, 0.0], normal: [0.0, 1.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: left_1, position: [0.006, 0.02707397274132157, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: left_2, position: [0.006, 0.01292602725873577, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: left_3, position: [0.006, 0.02707397274124315, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_1, position: [-0.006, 0.01153256259464942, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_2, position: [-0.006, 0.028467437405328762, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_3, position: [-0.006, 0.011532562594736001, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
  # orange-02: envelope, no palm contact, 2 contacts; form-closed (residual < 1e-12); placement pools/objects/household-2f.yaml:141
  - id: orange-02
    object: orange
    joints: {left_1: -0.2792996441675345, left_2: 0.0, left_3: 1.3, right_1: -0.2792996441675345, right_2: 0.0, right_3: 1.3}
    stops: {left_3: upper, right_3: upper}
    object_origin: [0.0, 0.055, 0.0]
    contacts:
      - {link: left_2, position: [0.006, 0.004598206241949855, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_2, position: [-0.006, 0.004598206241949855, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
  # orange-03: envelope, no palm contact, 4 contacts; form-closed (residual < 1e-12); placement pools/objects/household-2f.yaml:142
  - id: orange-03
    object: orange
    joints: {left_1: -0.1613382865842425, left_2: 0.0, left_3: 0.9018954843236143, right_1: -0.29912621912825804, right_2: 0.0, right_3: 1.0521260169195017}
    object_origin: [0.004, 0.065, 0.0]
    contacts:
      - {link: left_2, position: [0.006, 0.018694122363302864, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: left_3, position: [0.006, 0.021305877636710366, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_2, position: [-0.006, 0.014451813560222227, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_3, position: [-0.006, 0.025548186439794084, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
  # orange-04: envelope, palm contact, 6 contacts; form-closed (residual < 1e-12); placement pools/objects/household-2f.yaml:143
  - id: orange-04
    object: orange
    joints: {left_1: -0.2063221046486864, left_2: 0.46359694138914376, left_3: 1.1848172040823859, right_1: -0.8891419663839044, right_2: 1.3, right_3: 0.3550105680665004}
    stops: {right_2: upper}
    object_origin: [0.007, 0.038, 0.0]
    contacts:
      - {link: palm, position: [0.007, 0.0, 0.0], normal: [0.0, 1.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: left_1, position: [0.006, 0.02961418578988213, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: left_2, position: [0.006, 0.010385814210226392, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: left_3, position: [0.006, 0.029614185789748365, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_1, position: [-0.006, 0.006082762530289956, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_3, position: [-0.006, 0.009191294162106659, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
  # glue-stick-01: fingertip pinch, palm contact, 4 contacts; form-closed (residual < 1e-12); placement pools/objects/household-2f.yaml:148
  - id: glue-stick-01
    object: glue-stick
    joints: {left_1: 0.10880501028522854, left_2: 0.0, left_3: 0.0, right_1: 0.10880501028522854, right_2: 0.0, right_3: 0.0}
    object_origin: [0.0, 0.0475, 0.0]
    contacts:
      - {link: palm, position: [-0.01, 0.0, 0.0], normal: [0.0, 1.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: palm, position: [0.01, 0.0, 0.0], normal: [0.0, 1.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: left_3, position: [0.006, 0.012633687176963388, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_3, position: [-0.006, 0.012633687176963388, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
  # glue-stick-02: fingertip pinch, palm contact, 4 contacts; form-closed (residual < 1e-12); placement pools/objects/household-2f.yaml:149
  - id: glue-stick-02
    object: glue-stick
    joints: {left_1: 0.0656028970079497, left_2: 0.0, left_3: 0.0, right_1: 0.1514067897051574, right_2: 0.0, right_3: 0.0}
    object_origin: [-0.004, 0.0475, 0.0]
    contacts:
      - {link: palm, position: [-0.014, 0.0, 0.0], normal: [0.0, 1.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: palm, position: [0.006, 0.0, 0.0], normal: [0.0, 1.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: left_3, position: [0.006, 0.011853143658769584, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_3, position: [-0.006, 0.013578843762888143, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
  # glue-stick-03: fingertip pinch, palm contact, 3 contacts; form-closed (residual < 1e-12); placement pools/objects/household-2f.yaml:150
  - id: glue-stick-03
    object: glue-stick
    joints: {left_1: 0.20600695240870132, left_2: 0.0, left_3: 0.0, right_1: 0.006123111061751844, right_2: 0.0, right_3: 0.0}
    object_origin: [0.006, 0.048160021163855676, 0.0]
    contacts:
      - {link: palm, position: [0.012491727875367183, 0.0, 0.0], normal: [0.0, 1.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: left_3, position: [0.006, 0.016403985079303896, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_3, position: [-0.006, 0.01078468104284225, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
  # spice-jar-01: fingertip pinch, palm contact, 4 contacts; form-closed (residual < 1e-12); placement pools/objects/household-2f.yaml:155
  - id: spice-jar-01
    object: spice-jar
    joints: {left_1: 0.021023938925936823, left_2: 0.0, left_3: 0.0, right_1: 0.021023938925936823, right_2: 0.0, right_3: 0.0}
    object_origin: [0.0, 0.05, 0.0]
    contacts:
      - {link: palm, position: [-0.016999999999999998, 0.0, 0.0], normal: [0.0, 1.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: palm, position: [0.016999999999999998, 0.0, 0.0], normal: [0.0, 1.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: left_3, position: [0.006, 0.015252296560230244, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_3, position: [-0.006, 0.015252296560230244, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
  # spice-jar-02: fingertip pinch, palm contact, 3 contacts; form-closed (residual < 1e-12); placement pools/objects/household-2f.yaml:156
  - id: spice-jar-02
    object: spice-jar
    joints: {left_1: 0.0010891886781901122, left_2: 0.0, left_3: 0.0, right_1: 0.040685769840143646, right_2: 0.0, right_3: 0.0}
    object_origin: [-0.001, 0.050330977633782664, 0.0]
    contacts:
      - {link: palm, position: [-0.01709666011213183, 0.0, 0.0], normal: [0.0, 1.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: left_3, position: [0.006, 0.014994038020310105, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_3, position: [-0.006, 0.01618897663156049, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
  # book-01: fingertip pinch, palm contact, 4 contacts; form-closed (residual < 1e-12); placement pools/objects/household-2f.yaml:161
  - id: book-01
    object: book
    joints: {left_1: 0.10387463477067657, left_2: 0.0, left_3: 0.0, right_1: 0.10387463477067657, right_2: 0.0, right_3: 0.0}
    object_origin: [0.0, 0.055, 0.0]
    contacts:
      - {link: palm, position: [-0.0125, 0.0, 0.0], normal: [0.0, 1.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: palm, position: [0.0125, 0.0, 0.0], normal: [0.0, 1.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: left_3, position: [0.006, 0.031221625595023395, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_3, position: [-0.006, 0.031221625595023395, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
  # book-02: fingertip pinch, palm contact, 3 contacts; form-closed (residual < 1e-12); placement pools/objects/household-2f.yaml:162
  - id: book-02
    object: book
    joints: {left_1: 0.1105438371868805, left_2: 0.0, left_3: 0.0, right_1: 0.09666330393031244, right_2: 0.0, right_3: 0.0}
    object_origin: [0.004, 0.055650579777429286, 0.0]
    contacts:
      - {link: palm, position: [-0.0051794863928205995, 0.0, 0.0], normal: [0.0, 1.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: left_3, position: [0.006, 0.031142357628383806, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_3, position: [-0.006, 0.0324049722933328, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
  # book-03: fingertip pinch, palm contact, 3 contacts; form-closed (residual < 1e-12); placement pools/objects/household-2f.yaml:163
  - id: book-03
    object: book
    joints: {left_1: 0.06926838818192485, left_2: 0.0, left_3: 0.0, right_1: 0.13789469484984881, right_2: 0.0, right_3: 0.0}
    object_origin: [-0.006, 0.05545587254368671, 0.0]
    contacts:
      - {link: palm, position: [0.0042905879529973445, 0.0, 0.0], normal: [0.0, 1.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: left_3, position: [0.006, 0.03159463776096019, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_3, position: [-0.006, 0.03179799357941292, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
  # soap-01: envelope, no palm contact, 4 contacts; form-closed (residual < 1e-12); placement pools/objects/household-2f.yaml:169
  - id: soap-01
    object: soap
    joints: {left_1: -0.09090960404556227, left_2: 0.0, left_3: 0.984352742968128, right_1: -0.09090960404556227, right_2: 0.0, right_3: 0.984352742968128}
    object_origin: [0.0, 0.07, 0.0]
    contacts:
      - {link: left_2, position: [0.006, 0.02540833280246913, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.05, model: soft, torsion: 0.002}
      - {link: left_3, position: [0.006, 0.008805777446370431, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.05, model: soft, torsion: 0.002}
      - {link: right_2, position: [-0.006, 0.02540833280246913, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.05, model: soft, torsion: 0.002}
      - {link: right_3, position: [-0.006, 0.008805777446370431, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.05, model: soft, torsion: 0.002}
  # soap-02: envelope, no palm contact, 3 contacts; form-closed (residual < 1e-12); placement pools/objects/household-2f.yaml:170
  - id: soap-02
    object: soap
    joints: {left_1: -0.09127920505776985, left_2: 0.0, left_3: 1.3, right_1: -0.08933799356315265, right_2: 0.0, right_3: 0.7383820643983787}
    stops: {left_3: upper}
    object_origin: [0.0, 0.07, 0.0]
    contacts:
      - {link: left_2, position: [0.006, 0.028174704568895915, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.05, model: soft, torsion: 0.002}
      - {link: right_2, position: [-0.006, 0.029681423362663023, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.05, model: soft, torsion: 0.002}
      - {link: right_3, position: [-0.006, 0.008771229399349061, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.05, model: soft, torsion: 0.002}
  # soap-03: envelope, no palm contact, 4 contacts; form-closed (residual < 1e-12); placement pools/objects/household-2f.yaml:171
  - id: soap-03
    object: soap
    joints: {left_1: -0.07887894680723528, left_2: 0.0, left_3: 0.14972962568420928, right_1: -0.07887894680723528, right_2: 0.0, right_3: 0.14972962568420928}
    object_origin: [0.0, 0.08, 0.0]
    contacts:
      - {link: left_2, position: [0.006, 0.03555296155677196, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.05, model: soft, torsion: 0.002}
      - {link: left_3, position: [0.006, 0.004822717299996954, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.05, model: soft, torsion: 0.002}
      - {link: right_2, position: [-0.006, 0.03555296155677196, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.05, model: soft, torsion: 0.002}
      - {link: right_3, position: [-0.006, 0.004822717299996954, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.05, model: soft, torsion: 0.002}
  # mango-01: envelope, palm contact, 5 contacts; form-closed (residual < 1e-12); placement pools/objects/household-2f.yaml:179
  - id: mango-01
    object: mango
    joints: {left_1: -0.7559124153209849, left_2: 1.3, left_3: 0.765936219441705, right_1: -0.7559124153209849, right_2: 1.3, right_3: 0.765936219441705}
    stops: {left_2: upper, right_2: upper}
    object_origin: [0.0, 0.0325, 0.0]
    contacts:
      - {link: palm, position: [0.0, 0.0, 0.0], normal: [0.0, 1.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: left_1, position: [0.006, 0.012889429830529492, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: left_3, position: [0.006, 0.02192430838968664, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_1, position: [-0.006, 0.012889429830529492, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_3, position: [-0.006, 0.02192430838968664, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
  # mango-02: envelope, palm contact, 6 contacts; form-closed (residual < 1e-12); placement pools/objects/household-2f.yaml:180
  - id: mango-02
    object: mango
    joints: {left_1: -0.8365788530651478, left_2: 1.3, left_3: 0.8779160828199244, right_1: -0.6830735879167912, right_2: 1.209768171611243, right_3: 0.8356951773827901}
    stops: {left_2: upper}
    object_origin: [0.0, 0.03261479776588435, 0.0]
    contacts:
      - {link: palm, position: [-0.002284269845330064, 0.0, 0.0], normal: [0.0, 1.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: left_1, position: [0.006, 0.009322913229995938, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: left_3, position: [0.006, 0.030964962463558003, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_1, position: [-0.006, 0.016267964937606513, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_2, position: [-0.006, 0.022247050126053727, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_3, position: [-0.006, 0.021087975752755637, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
  # mango-03: envelope, palm contact, 6 contacts; form-closed (residual < 1e-12); placement pools/objects/household-2f.yaml:181
  - id: mango-03
    object: mango
    joints: {left_1: -0.6494880465725434, left_2: 1.2674036051118756, left_3: 0.6994164498616015, right_1: -0.8798583413111044, right_2: 1.3, right_3: 0.897578864409589}
    stops: {right_2: upper}
    object_origin: [0.002, 0.0325, 0.0]
    contacts:
      - {link: palm, position: [0.002, 0.0, 0.0], normal: [0.0, 1.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: left_1, position: [0.006, 0.015759105393650163, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: left_2, position: [0.006, 0.02409624306343682, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: left_3, position: [0.006, 0.018467811881448283, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_1, position: [-0.006, 0.009117460042121512, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_3, position: [-0.006, 0.02829352898299008, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
  # grapefruit-01: envelope, palm contact, 7 contacts; form-closed (residual < 1e-12); placement pools/objects/household-2f.yaml:186
  - id: grapefruit-01
    object: grapefruit
    joints: {left_1: -0.6435011087935417, left_2: 0.8145116961495957, left_3: 0.6785852289088075, right_1: -0.6435011087935417, right_2: 0.8145116961495957, right_3: 0.6785852289088075}
    object_origin: [0.0, 0.045, 0.0]
    contacts:
      - {link: palm, position: [0.0, 0.0, 0.0], normal: [0.0, 1.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: left_1, position: [0.006, 0.017999999999986877, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: left_2, position: [0.006, 0.021999999999989372, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: left_3, position: [0.006, 0.01800000000003768, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_1, position: [-0.006, 0.017999999999986877, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_2, position: [-0.006, 0.021999999999989372, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_3, position: [-0.006, 0.01800000000003768, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
  # grapefruit-02: envelope, palm contact, 7 contacts; form-closed (residual < 1e-12); placement pools/objects/household-2f.yaml:187
  - id: grapefruit-02
    object: grapefruit
    joints: {left_1: -0.7924357016943393, left_2: 0.9930178098054611, left_3: 0.4758822496617216, right_1: -0.5201042226254935, right_2: 0.6558459712918853, right_3: 0.8358865383332603}
    object_origin: [-0.003, 0.045, 0.0]
    contacts:
      - {link: palm, position: [-0.003, 0.0, 0.0], normal: [0.0, 1.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: left_1, position: [0.006, 0.012369316876840994, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: left_2, position: [0.006, 0.027630683123127768, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: left_3, position: [0.006, 0.012369316876911517, 0.0], normal: [1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_1, position: [-0.006, 0.022649503305773866, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_2, position: [-0.006, 0.017350496694252066, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
      - {link: right_3, position: [-0.006, 0.022649503305724548, 0.0], normal: [-1.0, 0.0, 0.0], friction: 0.8, model: soft, torsion: 0.002}
