#!/bin/bash
# The thesis' Figure 4.4 for a hand: the best value of the quality function
# along the annealing, for eigengrasp subspaces of dimension 1 to 6, averaged
# over objects and seeded runs. Writes OUT/trace-dK-OBJECT.csv (eigenhand plan
# --trace) and OUT/figure_4_4.svg and .csv (tools/planning/plot_figure_4_4.py).
#
#   tools/planning/figure_4_4.sh OUT [DESIGN [OBJECT ...]]
#     (default designs/human20; objects: names in pools/objects, default glass flask mug phone)
# Environment: EIGENHAND (default build/eigenhand), RUNS (5), ITERATIONS (70000),
# DIMENSIONS ("1 2 3 4 5 6"), PLAN_ARGS (default --hold-object).
set -euo pipefail
cd "$(dirname "$0")/../.."
out=${1:?usage: tools/planning/figure_4_4.sh OUT [DESIGN [OBJECT ...]]}
design=${2:-designs/human20}
shift $(( $# >= 2 ? 2 : $# ))
objects=("$@")
[ ${#objects[@]} -eq 0 ] && objects=(glass flask mug phone)
bin=${EIGENHAND:-build/eigenhand}
mkdir -p "$out"
for k in ${DIMENSIONS:-1 2 3 4 5 6}; do
  for o in "${objects[@]}"; do
    echo "figure_4_4: $design, $k eigengrasp(s), $o ..." >&2
    # --best 1: the closing is not what this figure measures.
    # shellcheck disable=SC2086
    "$bin" plan --design "$design" --object "pools/objects/$o.obj" --dimensions "$k" --runs "${RUNS:-5}" \
      --iterations "${ITERATIONS:-70000}" --best 1 ${PLAN_ARGS---hold-object} -q \
      --trace "$out/trace-d$k-$o.csv" --trace-every 1000 || [ $? -eq 1 ]
  done
done
/usr/bin/python3 tools/planning/plot_figure_4_4.py "$out"
