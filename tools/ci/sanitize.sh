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
configure_sanitized_tree "$dir"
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
