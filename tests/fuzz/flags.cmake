# EIGENHAND_FUZZ=ON: every target is compiled with ASan + UBSan (clang), and
# the input-reading sources listed in tests/fuzz/CMakeLists.txt also with
# libFuzzer's coverage instrumentation (-fsanitize=fuzzer-no-link; on the
# numerical code it would only slow the build and the fuzzing). The fuzz
# targets alone link the libFuzzer runtime. The test suite can be built in the
# same tree (tools/ci/sanitize.sh does, and tools/ci/fuzz.sh then reuses it).
# Included by the top-level CMakeLists.txt before any target.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "EIGENHAND_FUZZ needs clang: CC=clang-14 CXX=clang++-14 (see tools/ci/sanitize.sh)")
endif()
# UBSan checks our own code; the inline code of the libraries' headers
# (/usr/include: Eigen, the standard library, yaml-cpp, CLI11, ...) is left
# out of UBSan by tests/fuzz/ubsan_ignore.txt (AddressSanitizer still checks
# every access there): the tree compiles about a third faster so.
add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer
  -fsanitize-ignorelist=${CMAKE_CURRENT_LIST_DIR}/ubsan_ignore.txt)
add_link_options(-fsanitize=address,undefined)
