# Sourced by sanitize.sh and fuzz.sh: the one clang-14 AddressSanitizer +
# UndefinedBehaviorSanitizer tree both use (EIGENHAND_FUZZ=ON, tests/fuzz/flags.cmake):
# the library, the eigenhand binary, the tests and the libFuzzer targets.
#
# -O1 -gline-tables-only: file:line in every report at a fraction of full
# debug info's compile time. RelWithDebInfo with its flags replaced, so no
# -DNDEBUG: assert() and Eigen's bounds checks are on too. CGAL's jet fitting
# (GPL-only optional code, the slowest file to compile) and the benchmarks are
# left out; the Eigen curvature fit stays tested.
configure_sanitized_tree() {
  CC=clang-14 CXX=clang++-14 cmake -S . -B "$1" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" -DEIGENHAND_FUZZ=ON \
    -DEIGENHAND_BUILD_TESTS=ON -DEIGENHAND_BUILD_BENCHMARKS=OFF -DEIGENHAND_WITH_CGAL=OFF >/dev/null
}

# Sanitizer run-time options: any report fails the process.
export_sanitizer_options() {
  local src=$1
  export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:check_initialization_order=1${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
  export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1${UBSAN_OPTIONS:+:$UBSAN_OPTIONS}"
  export LSAN_OPTIONS="suppressions=$src/tools/ci/lsan.supp:print_suppressions=0${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
}
