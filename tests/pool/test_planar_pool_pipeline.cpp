// The build-planar pipeline (lib/analysis/planar_pool_build) called as a
// library: its pool text and report equal what the CLI writes and prints
// for the same objects; its counts add up (every placement is rejected,
// open or kept; kept = pinches + envelopes; --transpose doubles the pool
// with ids NAME-T that the pool reads back); and a malformed objects file
// throws io::InputError with its file and line.
#include <gtest/gtest.h>

#include "lib/analysis/planar_pool_build.hpp"
#include "lib/io/input_error.hpp"
#include "support/fixtures.hpp"
#include "support/run_command.hpp"
#include "support/temp_files.hpp"

namespace eigenhand::analysis {
namespace {

BuildPlanarRequest request(const std::string& output) {
  BuildPlanarRequest r;
  r.objects_file = test::data("pools/objects/household-2f.yaml");
  r.output = output;
  r.design_arg = test::data("designs/gripper2f");
  return r;
}

TEST(BuildPlanarPipeline, WritesWhatTheCliWrites) {
  test::TempDir dir;
  BuildPlanarRequest r = request(dir.file("p.yaml"));
  r.transpose = true;
  const BuildPlanarOutcome out = run_build_planar(test::gripper2f(), r);
  const auto cli = test::run("pool build-planar --design " + r.design_arg + " --objects " + r.objects_file + " -o " +
                             r.output + " --transpose");
  ASSERT_EQ(cli.code, 0) << cli.output;
  EXPECT_EQ(out.text, test::read_text(r.output));
  EXPECT_EQ(out.report + "wrote " + r.output + " (" + std::to_string(out.pool.grasps.size()) + " grasps)\n", cli.output);
}

TEST(BuildPlanarPipeline, CountsAddUp) {
  test::TempDir dir;
  BuildPlanarRequest r = request(dir.file("p.yaml"));
  const BuildPlanarOutcome plain = run_build_planar(test::gripper2f(), r);
  EXPECT_EQ(plain.placements, plain.rejected + plain.open + plain.kept);
  EXPECT_EQ(plain.kept, plain.pinches + plain.envelopes);
  EXPECT_EQ(static_cast<int>(plain.pool.grasps.size()), plain.kept);
  EXPECT_GT(plain.kept, 0);

  r.keep_all = true;
  r.transpose = true;
  const BuildPlanarOutcome all = run_build_planar(test::gripper2f(), r);
  EXPECT_EQ(all.kept, plain.kept + plain.open);  // the open ones are kept too
  ASSERT_EQ(all.pool.grasps.size(), 2u * static_cast<std::size_t>(all.kept));
  for (int i = 0; i < all.kept; ++i)
    EXPECT_EQ(all.pool.grasps[static_cast<std::size_t>(all.kept + i)].id,
              all.pool.grasps[static_cast<std::size_t>(i)].id + "-T");
}

TEST(BuildPlanarPipeline, MalformedObjectsFileThrowsWithItsLine) {
  test::TempDir dir;
  BuildPlanarRequest r = request(dir.file("p.yaml"));
  r.objects_file = dir.write("objects.yaml", "format: eigenhand-objects/1\nobjects: 3\n");
  try {
    run_build_planar(test::gripper2f(), r);
    FAIL() << "no error";
  } catch (const io::InputError& e) {
    EXPECT_EQ(e.file(), r.objects_file);
    EXPECT_EQ(e.line(), 2);
  }
}

}  // namespace
}  // namespace eigenhand::analysis
