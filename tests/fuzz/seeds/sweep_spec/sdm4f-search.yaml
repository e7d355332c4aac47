format: eigenhand-sweep/1
design: ../designs/sdm4f/sdm4f.yaml
objects: [../pools/objects/mug.obj, {mesh: ../pools/objects/phone.obj, name: phone, candidates: 2}]
grid:
  torque_ratio: {from: 0.2, to: 1.0, step: 0.4}
search:
  parameters: [torque_ratio, stiffness_ratio]
  bounds: [[0.2, 1.0], [0.1, 1.0]]
  global: crs2
  global_evaluations: 5
  local: cobyla
  local_evaluations: 3
  objective: count
  seed: 7
