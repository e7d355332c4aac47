# A small sweep (CI, a quick look): 2 x 3 cells, 12 candidates of two objects.
format: eigenhand-sweep/1
design: ../designs/sdm4f
candidates: 12
objects:
  - ../pools/objects/glass.obj
  - {mesh: ../pools/objects/mug.obj, name: mug}
grid:
  torque_ratio: [0.4, 0.8]
  stiffness_ratio: {from: 0.1, to: 0.5, step: 0.2}
output: ../sweep-sdm4f-small
search:                    # NLopt past the grid, over the same two ratios (bounds: the design's)
  global: direct_l
  global_evaluations: 8
  local: bobyqa
  local_evaluations: 6
  objective: surrogate     # or count
