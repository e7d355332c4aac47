#!/usr/bin/env bash
# AddressSanitizer + UndefinedBehaviorSanitizer build of eigenhand and its
# test suite (clang-14, tools/ci/sanitized_tree.sh), then the whole ctest
# suite in it. CI runs it (README, "build, then run every test").
#
#   tools/ci/sanitize.sh [BUILD_DIR]      (default build-sanitize)
#
# Any UB report aborts the test (-fno-sanitize-recover=undefined); leaks are
# reported (detect_leaks=1) except those in third-party frames listed, with
# reasons, in tools/ci/lsan.supp.
# Every test runs, the heaviest on smaller inputs: EIGENHAND_TEST_SCALE
# (default here 0.25; tests/support/test_scale.hpp) shrinks their pools,
# kill counts and sweeps, never the checks.
# The test programs' own code is not instrumented here: it is taken from the
# plain tree PLAIN_TREE (default build, the README's Release tree) when that
# tree was configured from these sources with clang++-14; its test code is
# brought up to date first (target eigenhand_test_code, nothing to do after
# the README's build). PLAIN_TREE=none compiles it in this tree instead.
# Environment: JOBS (default 2), CTEST_JOBS (default JOBS; 3 on 2 cores was
# slower: 249 s against 200 s), NICE (default 0), CTEST_ARGS (extra
# ctest args), EIGENHAND_TEST_SCALE. Timing: tools/ci/README.md.
set -euo pipefail
cd "$(dirname "$0")/../.."
src=$PWD
dir=${1:-build-sanitize}
jobs=${JOBS:-2}
nice_level=${NICE:-0}
# shellcheck source=tools/ci/sanitized_tree.sh
. tools/ci/sanitized_tree.sh
start=$(date +%s)
code_from=$(test_code_tree "${PLAIN_TREE:-build}")
[ "${PLAIN_TREE:-}" = none ] && code_from=none
if [ "$code_from" != none ]; then
  echo "sanitize: the test programs' code from $code_from"
  nice -n "$nice_level" cmake --build "$code_from" -j"$jobs" --target eigenhand_test_code
else
  echo "sanitize: the test programs' code compiled in $dir (no plain clang++-14 tree of these sources at ${PLAIN_TREE:-build})"
fi
configure_sanitized_tree "$dir" "$code_from"
nice -n "$nice_level" cmake --build "$dir" -j"$jobs"
built=$(date +%s)
export_sanitizer_options "$src"
export EIGENHAND_TEST_SCALE=${EIGENHAND_TEST_SCALE:-0.25}
rc=0
# shellcheck disable=SC2086
nice -n "$nice_level" ctest --test-dir "$dir" --output-on-failure -j"${CTEST_JOBS:-$jobs}" ${CTEST_ARGS:-} || rc=$?
end=$(date +%s)
echo "sanitize: build $((built - start)) s, tests $((end - built)) s, total $((end - start)) s (rc $rc)"
exit $rc
