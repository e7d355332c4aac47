// What a test program knows of the build tree it is linked in. These two
// functions are compiled into each test program by its own tree
// (tests/support/build_tree.cpp); the rest of a program's code may have been
// compiled by another tree of the same sources (EIGENHAND_TEST_CODE_FROM in
// tests/CMakeLists.txt: the sanitized tree links the plain tree's test code).
#pragma once

namespace eigenhand::test {

// The path of this tree's eigenhand binary (the CLI under test). A string
// literal: safe to use between fork() and exec().
const char* eigenhand_binary();

// True in the sanitized tree, whose library and CLI carry AddressSanitizer
// and UndefinedBehaviorSanitizer (the test programs' own code does not).
bool code_under_test_sanitized();

}  // namespace eigenhand::test
