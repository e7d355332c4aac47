#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz) in the sanitized tree
# (tools/ci/sanitized_tree.sh: clang-14, ASan + UBSan, the tree sanitize.sh
# builds and tests; only the fuzz targets are built if it is not there yet)
# and runs each for a bounded time; fails on the first crash, leak, uncaught
# exception, timeout (> 10 s per input) or memory blow-up (> 2 GB).
#
#   tools/ci/fuzz.sh [SECONDS_PER_TARGET]    (default 20; CI runs 5)
#
# Environment:
#   BUILD_DIR  build folder (default build-sanitize)
#   TARGETS    space-separated subset of the targets (default: all)
#   RUNS       run each target for this many executions instead of a time
#              (the long run of tests/fuzz/README.md: RUNS=1000000)
#   JOBS       build jobs (default 2); NICE (default 0; the long run: 19)
#   FUZZ_JOBS  targets fuzzed at a time (default JOBS)
#   TIMEOUT    seconds one input may take before it counts as a hang (default
#              10; wall time, so a long run at nice 19 beside other work uses
#              60 to tell starvation from a hang)
#   SKIP_BUILD=1  use the targets already built (e.g. two runs side by side on TARGETS subsets)
# The corpus of each target, grown across runs, is BUILD_DIR/corpus/TARGET,
# seeded from the shipped designs, pools, objects and examples (and
# tests/fuzz/seeds, tests/fuzz/regressions); crash inputs land in
# BUILD_DIR/artifacts/ and logs in BUILD_DIR/logs/.
set -euo pipefail
cd "$(dirname "$0")/../.."
src=$PWD
secs=${1:-20}
dir=${BUILD_DIR:-build-sanitize}
jobs=${JOBS:-2}
nice_level=${NICE:-0}
all="fuzz_pool fuzz_design_spec fuzz_urdf fuzz_mesh fuzz_obj fuzz_ply fuzz_optimize_spec fuzz_planar_objects
  fuzz_sweep_spec fuzz_eigengrasps fuzz_postures_csv fuzz_operator_stream"
targets=${TARGETS:-$all}
# shellcheck source=tools/ci/sanitized_tree.sh
. tools/ci/sanitized_tree.sh

start=$(date +%s)
if [ -z "${SKIP_BUILD:-}" ]; then
  configure_sanitized_tree "$dir"
  # shellcheck disable=SC2086
  nice -n "$nice_level" cmake --build "$dir" -j"$jobs" --target $targets
fi
built=$(date +%s)

seeds() {  # the shipped files each target starts from
  case $1 in
    fuzz_pool) ls pools/*.yaml tests/fuzz/seeds/pool/* ;;
    fuzz_design_spec) ls designs/*/*.yaml ;;
    fuzz_urdf) ls designs/*/*.urdf ;;
    fuzz_mesh) ls tests/fuzz/seeds/mesh/* ;;
    fuzz_obj) ls tests/fuzz/seeds/obj/* pools/objects/*.obj ;;
    fuzz_ply) ls tests/fuzz/seeds/ply/* pools/objects/*.ply ;;
    fuzz_optimize_spec) ls examples/*.yaml tests/fuzz/seeds/optimize_spec/* ;;
    fuzz_planar_objects) ls pools/objects/*.yaml tests/fuzz/seeds/planar_objects/* ;;
    fuzz_sweep_spec) ls examples/sweep-*.yaml tests/fuzz/seeds/sweep_spec/* ;;
    fuzz_eigengrasps) ls designs/*/eigengrasps.yaml examples/eigengrasps/*.yaml ;;
    fuzz_postures_csv) ls tests/fuzz/seeds/postures_csv/* ;;
    fuzz_operator_stream) ls tests/fuzz/seeds/operator_stream/* ;;
  esac
  ls tests/fuzz/regressions/"${1#fuzz_}"/* 2>/dev/null || true
}
dict() {
  case $1 in
    fuzz_urdf) echo "-dict=$src/tests/fuzz/urdf.dict" ;;
    fuzz_obj) echo "-dict=$src/tests/fuzz/obj.dict" ;;
    fuzz_ply) echo "-dict=$src/tests/fuzz/ply.dict" ;;
    fuzz_postures_csv | fuzz_operator_stream) echo "-dict=$src/tests/fuzz/postures_csv.dict" ;;
    fuzz_mesh*) ;;
    *) echo "-dict=$src/tests/fuzz/yaml.dict" ;;
  esac
}

export_sanitizer_options "$src"
mkdir -p "$dir/logs" "$dir/artifacts"
# One target: its corpus, its run, its summary line in $dir/logs/TARGET.result
# (the first word its exit code).
fuzz_one() {
  local t=$1 corpus="$dir/corpus/$1" log="$dir/logs/$1.log" limit rc=0 execs
  mkdir -p "$corpus" "$dir/seeds/$t"
  for f in $(seeds "$t"); do cp "$f" "$dir/seeds/$t/"; done
  if [ -n "${RUNS:-}" ]; then limit="-runs=$RUNS"; else limit="-max_total_time=$secs"; fi
  # shellcheck disable=SC2046
  nice -n "$nice_level" "$dir/fuzz/$t" $limit -timeout="${TIMEOUT:-10}" -rss_limit_mb=2048 -max_len=4096 $(dict "$t") \
    -print_final_stats=1 -artifact_prefix="$dir/artifacts/$t-" "$corpus" "$dir/seeds/$t" >"$log" 2>&1 || rc=$?
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo "?")
  echo "$rc fuzz: $t: $execs executions, corpus $(ls "$corpus" | wc -l) inputs, rc $rc" >"$dir/logs/$t.result"
}
# FUZZ_JOBS targets at a time (default JOBS: each libFuzzer process uses one
# core); the summaries are printed in the targets' order whatever the order
# they finish in.
running=0
for t in $targets; do
  rm -f "$dir/logs/$t.result"
  fuzz_one "$t" &
  running=$((running + 1))
  if [ "$running" -ge "${FUZZ_JOBS:-$jobs}" ]; then
    wait -n || true
    running=$((running - 1))
  fi
done
wait || true
failed=()
for t in $targets; do
  result="$dir/logs/$t.result"
  if [ ! -f "$result" ]; then
    echo "fuzz: $t: no result (the run did not finish)"
    failed+=("$t")
    continue
  fi
  read -r rc line <"$result"
  echo "$line"
  if [ "$rc" -ne 0 ]; then
    failed+=("$t")
    log="$dir/logs/$t.log"
    grep -E "ERROR|SUMMARY|==[0-9]+==|runtime error|uncaught|fuzz check|Test unit written" "$log" | head -20 || true
    tail -40 "$log"
  fi
done
end=$(date +%s)
echo "fuzz: build $((built - start)) s, fuzzing $((end - built)) s"
if [ ${#failed[@]} -ne 0 ]; then
  echo "fuzz: FAILED: ${failed[*]} (crash inputs in $dir/artifacts/)"
  exit 1
fi
