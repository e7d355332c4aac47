# The main job: the thesis' global gripper optimization (§6.4.2-6.4.3, Table
# 6.2) on the shipped household pool with transposes (140 grasps as in the
# seed). Run: build/eigenhand optimize   (this spec is the default)
format: eigenhand-optimize/1
design: ../designs/gripper2f
pool: ../pools/household-2f.yaml
transpose: true
# Free parameters and bounds come from the design (l in [-5, 5] mm, k in
# [0.001, 0.002] N m/rad, the thesis' build); the baseline is the design's
# ad-hoc values (l = 5 mm, k = 0.001 N m/rad).
tendon_force: 1.0      # N (delta)
backend: ipm           # structure-exploiting interior point (fast); ipopt: the reference
output: ../build/optimize-gripper2f-household
