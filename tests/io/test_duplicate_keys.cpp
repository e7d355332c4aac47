// A key given twice is refused by every loader (they all read through
// io::Node), naming the file, the key and both lines: each shipped file below
// with one of its keys repeated on the next line.
#include <gtest/gtest.h>

#include <string>

#include "lib/design/optimize_spec.hpp"
#include "lib/model/design_loader.hpp"
#include "lib/planner/eigengrasps.hpp"
#include "lib/sweep/sweep_spec.hpp"
#include "tests/support/temp_files.hpp"

namespace {

using eigenhand::io::InputError;
namespace test = eigenhand::test;

const std::string kData = EIGENHAND_DATA_DIR;

// The shipped file `rel` with the line holding `needle` given twice; returns
// the copy's path and the 1-based line of the original.
std::string with_repeated_line(const test::TempDir& dir, const std::string& rel, const std::string& needle, int* line) {
  const std::string text = test::read_text(kData + "/" + rel);
  *line = test::line_of(text, needle);
  const auto start = text.rfind('\n', text.find(needle)) + 1;
  const auto end = text.find('\n', start) + 1;
  const std::string name = rel.substr(rel.rfind('/') + 1);
  return dir.write(name, text.substr(0, end) + text.substr(start, end - start) + text.substr(end));
}

template <typename Load>
void expect_duplicate(const std::string& file, int first, const std::string& key, const Load& load) {
  try {
    load(file);
    ADD_FAILURE() << file << ": accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              file + ":" + std::to_string(first + 1) + ": duplicate key '" + key + "' (first at line " + std::to_string(first) + ")");
  }
}

TEST(DuplicateKeys, DesignUrdf) {
  test::TempDir dir;
  int line = 0;
  const std::string f = with_repeated_line(dir, "designs/gripper2f/gripper2f.yaml", "urdf: gripper2f.urdf", &line);
  expect_duplicate(f, line, "urdf", [](const std::string& p) { eigenhand::model::load_design(p); });
}

TEST(DuplicateKeys, OptimizeSpecPool) {
  test::TempDir dir;
  int line = 0;
  const std::string f = with_repeated_line(dir, "examples/gripper2f-household.yaml", "pool: ../pools/household-2f.yaml", &line);
  expect_duplicate(f, line, "pool", [](const std::string& p) { eigenhand::design::load_optimize_spec(p); });
}

TEST(DuplicateKeys, SweepOutput) {
  test::TempDir dir;
  int line = 0;
  const std::string f = with_repeated_line(dir, "examples/sweep-sdm4f-small.yaml", "output: ../sweep-sdm4f-small", &line);
  expect_duplicate(f, line, "output", [](const std::string& p) { eigenhand::sweep::load_sweep_spec(p); });
}

TEST(DuplicateKeys, EigengraspMin) {
  test::TempDir dir;
  int line = 0;
  const std::string f = with_repeated_line(dir, "designs/gripper2f/eigengrasps.yaml", "    min: -0.6", &line);
  const auto m = eigenhand::model::load_design(kData + "/designs/gripper2f");
  expect_duplicate(f, line, "min", [&](const std::string& p) { eigenhand::planner::load_eigengrasps(p, m); });
}

}  // namespace
