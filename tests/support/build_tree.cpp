// Compiled by each build tree into each of its test programs, with that
// tree's facts (tests/CMakeLists.txt, eigenhand_test): see build_tree.hpp.
#include "tests/support/build_tree.hpp"

namespace eigenhand::test {

const char* eigenhand_binary() { return EIGENHAND_BINARY_PATH; }

bool code_under_test_sanitized() { return EIGENHAND_SANITIZED_TREE != 0; }

}  // namespace eigenhand::test
