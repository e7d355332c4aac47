# Sourced by sanitize.sh and fuzz.sh: the one clang-14 AddressSanitizer +
# UndefinedBehaviorSanitizer tree both use (EIGENHAND_FUZZ=ON, tests/fuzz/flags.cmake):
# the library, the eigenhand binary, the tests and the libFuzzer targets.
#
# -O1 -gline-tables-only: file:line in every report at a fraction of full
# debug info's compile time. RelWithDebInfo with its flags replaced, so no
# -DNDEBUG: assert() and Eigen's bounds checks are on too. CGAL's jet fitting
# (GPL-only optional code, the slowest file to compile) and the benchmarks are
# left out; the Eigen curvature fit stays tested.
#
#   configure_sanitized_tree DIR [TEST_CODE_FROM]
# TEST_CODE_FROM (an absolute path, or "none"): the plain tree whose test
# programs' code archives the test programs link (EIGENHAND_TEST_CODE_FROM,
# tests/CMakeLists.txt); "none" compiles them here. Without it the tree keeps
# what it was configured with.
configure_sanitized_tree() {
  local code_from=()
  case ${2:-} in
    "") ;;
    none) code_from=(-DEIGENHAND_TEST_CODE_FROM=) ;;
    *) code_from=(-DEIGENHAND_TEST_CODE_FROM="$2") ;;
  esac
  CC=clang-14 CXX=clang++-14 cmake -S . -B "$1" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" -DEIGENHAND_FUZZ=ON \
    -DEIGENHAND_BUILD_TESTS=ON -DEIGENHAND_BUILD_BENCHMARKS=OFF -DEIGENHAND_WITH_CGAL=OFF "${code_from[@]}" >/dev/null
}

# Prints the absolute path of PLAIN if it is a tree the sanitized one can take
# the test programs' code from (configured from this source folder with
# clang++-14, not itself a sanitized tree), else "none".
test_code_tree() {
  local cache=$1/CMakeCache.txt
  if [ -f "$cache" ] && grep -qx "CMAKE_HOME_DIRECTORY:INTERNAL=$PWD" "$cache" \
    && grep -q '^CMAKE_CXX_COMPILER:.*=.*clang++-14$' "$cache" && ! grep -qx 'EIGENHAND_FUZZ:BOOL=ON' "$cache" \
    && grep -qx 'EIGENHAND_BUILD_TESTS:BOOL=ON' "$cache"; then
    (cd "$1" && pwd)
  else
    echo none
  fi
}

# Sanitizer run-time options: any report fails the process.
export_sanitizer_options() {
  local src=$1
  export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:check_initialization_order=1${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
  export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1${UBSAN_OPTIONS:+:$UBSAN_OPTIONS}"
  export LSAN_OPTIONS="suppressions=$src/tools/ci/lsan.supp:print_suppressions=0${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
}
