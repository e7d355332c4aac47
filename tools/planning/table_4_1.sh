#!/bin/bash
# The thesis' Table 4.1 for one hand: form-closed grasps of the 20 best
# pre-grasps found in a 2-D eigengrasp subspace, mean and SD over 5 seeded
# runs of 70,000 iterations, per object; a Markdown row on stdout, progress
# and each run's summary on stderr.
#
#   tools/planning/table_4_1.sh DESIGN [OBJECT ...]   (objects: names in pools/objects, default
#                                                       glass flask mug phone airplane sphere box)
# Environment: EIGENHAND (default build/eigenhand), RUNS (5), ITERATIONS (70000),
# DIMENSIONS (2), PLAN_ARGS (more options, e.g. --hold-object for a dexterous hand).
set -euo pipefail
cd "$(dirname "$0")/../.."
design=${1:?usage: tools/planning/table_4_1.sh DESIGN [OBJECT ...]}
shift
objects=("$@")
[ ${#objects[@]} -eq 0 ] && objects=(glass flask mug phone airplane sphere box)
bin=${EIGENHAND:-build/eigenhand}
row="| $(basename "${design%.yaml}") |"
for o in "${objects[@]}"; do
  echo "table_4_1: $design on $o ..." >&2
  # shellcheck disable=SC2086
  out=$("$bin" plan --design "$design" --object "pools/objects/$o.obj" --runs "${RUNS:-5}" \
    --iterations "${ITERATIONS:-70000}" --dimensions "${DIMENSIONS:-2}" ${PLAN_ARGS:-})
  line=$(printf '%s\n' "$out" | grep '^form-closed grasps of the')
  echo "  $line" >&2
  mean=$(printf '%s\n' "$line" | sed -E 's/.*mean ([0-9.]+), SD ([0-9.]+).*/\1/')
  sd=$(printf '%s\n' "$line" | sed -E 's/.*mean ([0-9.]+), SD ([0-9.]+).*/\2/')
  row="$row $mean | $sd |"
done
echo "| hand |$(printf ' %s avg | SD |' "${objects[@]}")"
echo "|---|$(printf -- '---|---|%.0s' "${objects[@]}")"
echo "$row"
