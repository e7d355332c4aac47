# The thesis' design sweep (§6.4.1, Figure 6.4): the SDM hand over its two
# named ratios, every candidate grasp of the five test objects re-closed in
# every cell. 5 x 10 = 50 cells x 2,000 candidates.
#   eigenhand sweep examples/sweep-sdm4f.yaml             (or: mpirun -np N eigenhand sweep ...)
format: eigenhand-sweep/1
design: ../designs/sdm4f
candidates: 400            # per object (the thesis: 150-1000)
objects:
  - ../pools/objects/glass.obj
  - ../pools/objects/flask.obj
  - ../pools/objects/mug.obj
  - ../pools/objects/phone.obj
  - ../pools/objects/airplane.obj
grid:                      # first parameter: x axis of the plots; second: y
  torque_ratio: {from: 0.2, to: 1.0, step: 0.2}      # distal / proximal moment arm
  stiffness_ratio: {from: 0.1, to: 1.0, step: 0.1}   # distal / proximal stiffness
closing: {}                # ClosingSettings overrides (friction, contact_tolerance, ...); defaults as `eigenhand candidates`
output: ../sweep-sdm4f     # folder: sweep.csv, sweep.json, plots/, cells/ (the checkpoint)
search:                    # NLopt past the grid over the same two ratios, within the design's bounds
  global: direct_l         # DIRECT-L from the box centre: 16 points of the whole box
  global_evaluations: 16
  local: bobyqa            # then BOBYQA from the global stage's best
  local_evaluations: 8
  objective: count         # the grid's own measure (normalized stable counts); README: why not the surrogate here
