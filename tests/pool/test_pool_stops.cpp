// The pool key `stops`: the loader's errors (exact text, file and line), its
// warning for a joint at a limit with no stop, the writer's round trip, the
// transpose, and `eigenhand analyze` reporting the warning.
#include <gtest/gtest.h>

#include <filesystem>

#include "lib/io/input_error.hpp"
#include "lib/pool/pool_writer.hpp"
#include "lib/pool/transpose.hpp"
#include "tests/support/build_tree.hpp"
#include "tests/support/stop_pinch.hpp"
#include "tests/support/temp_files.hpp"

using namespace eigenhand;

namespace {

// The message load_pool throws for `text`, or "" if it loads.
std::string load_error(const model::HandModel& m, const std::string& text, std::string* file = nullptr) {
  test::TempDir dir;
  const std::string path = dir.write("p.yaml", text);
  if (file) *file = path;
  try {
    pool::load_pool(path, m);
  } catch (const io::InputError& e) {
    return std::string(e.what()).substr(path.size());
  }
  return "";
}

}  // namespace

TEST(PoolStops, EachBadStopIsAnErrorAtItsLine) {
  const model::HandModel m = test::stop_pinch_model();
  // (line 7 holds the stops)
  EXPECT_EQ(load_error(m, test::stop_pinch_pool("    stops: {left_9: upper}\n")),
            ":7: grasps[0].stops.left_9: design 'gripper2f' has no joint 'left_9'");
  EXPECT_EQ(load_error(m, test::stop_pinch_pool("    stops: {left_3: top}\n")),
            ":7: grasps[0].stops.left_3: joint 'left_3': expected upper or lower (the limit it rests on), got 'top'");
  EXPECT_EQ(load_error(m, test::stop_pinch_pool("    stops: {left_3: lower}\n")),
            ":7: grasps[0].stops.left_3: grasp 'pinch': joint 'left_3' rests on its lower stop, but its posture 0.0 is not "
            "its lower limit -1.0 (within 1e-9; set the joint to -1.0 or drop the stop)");
  EXPECT_EQ(load_error(m, test::stop_pinch_pool("    stops: {left_1: upper}\n")),
            ":7: grasps[0].stops.left_1: grasp 'pinch': joint 'left_1' rests on its upper stop, but its posture 0.0 is not "
            "its upper limit 1.3 (within 1e-9; set the joint to 1.3 or drop the stop)");
  EXPECT_EQ(load_error(m, test::stop_pinch_pool("    stops: [left_3]\n")),
            ":7: grasps[0].stops: expected a map of joint names to upper or lower, e.g. {JOINT: upper}");
  // Within 1e-9 of the limit is at it; 2e-9 is not.
  std::string text = test::replace_once(test::stop_pinch_pool(), "left_3: 0.0,", "left_3: -9.0e-10,");
  EXPECT_EQ(load_error(m, text), "");
  text = test::replace_once(test::stop_pinch_pool(), "left_3: 0.0,", "left_3: -2.0e-9,");
  EXPECT_EQ(load_error(m, text),
            ":7: grasps[0].stops.left_3: grasp 'pinch': joint 'left_3' rests on its upper stop, but its posture -2e-09 is not "
            "its upper limit 0.0 (within 1e-9; set the joint to 0.0 or drop the stop)");
}

TEST(PoolStops, AStopOnAFixedJointIsAnError) {
  // gripper2f with a fixed fingertip joint added to its URDF.
  test::TempDir dir;
  const std::filesystem::path src = test::data("designs/gripper2f");
  for (const char* f : {"gripper2f.yaml", "gripper2f.urdf"}) std::filesystem::copy_file(src / f, dir.path() / f);
  const std::string urdf = test::read_text(dir.file("gripper2f.urdf"));
  dir.write("gripper2f.urdf",
            test::replace_once(urdf, "</robot>",
                               "  <link name=\"left_tip\"/>\n"
                               "  <joint name=\"left_tip_mount\" type=\"fixed\"><parent link=\"left_3\"/><child link=\"left_tip\"/>"
                               "<origin xyz=\"0 0.036 0\"/></joint>\n</robot>"));
  const model::HandModel m = model::load_design(dir.file("gripper2f.yaml"));
  ASSERT_GE(m.joint_index("left_tip_mount"), 0);
  const std::string text = test::replace_once(test::stop_pinch_pool("    stops: {left_tip_mount: upper}\n"), "left_3: 0.0,",
                                              "left_3: 0.1,");
  EXPECT_EQ(load_error(m, text), ":7: grasps[0].stops.left_tip_mount: joint 'left_tip_mount' is fixed: only a moving joint "
                                 "rests on a stop");
}

TEST(PoolStops, WriterRoundTripsStopsIdentically) {
  const model::HandModel m = test::stop_pinch_model();
  test::TempDir dir;
  const pool::Pool p = pool::load_pool(dir.write("in.yaml", test::stop_pinch_pool("    stops: {right_3: upper, left_3: upper}\n")), m);
  ASSERT_EQ(p.grasps[0].stops.size(), 2u);
  EXPECT_LT(p.grasps[0].stops[0].first, p.grasps[0].stops[1].first);  // dof order, whatever the file's order
  const std::string text = pool::render_pool(p, m);
  EXPECT_NE(text.find("\n    stops: {left_3: upper, right_3: upper}\n"), std::string::npos) << text;
  const pool::Pool back = pool::load_pool(dir.write("out.yaml", text), m);
  EXPECT_EQ(back.grasps[0].stops, p.grasps[0].stops);
  EXPECT_EQ(pool::render_pool(back, m), text);
  // A grasp without stops writes no key.
  pool::Pool none = p;
  none.grasps[0].stops.clear();
  EXPECT_EQ(pool::render_pool(none, m).find("stops"), std::string::npos);
  // A lower stop at a lower limit.
  pool::Pool low = p;
  const int l1 = m.joints[static_cast<std::size_t>(m.joint_index("left_1"))].dof;
  low.grasps[0].q[l1] = -1.0;
  low.grasps[0].stops.insert(low.grasps[0].stops.begin(), {l1, -1});
  const std::string low_text = pool::render_pool(low, m);
  EXPECT_NE(low_text.find("stops: {left_1: lower, left_3: upper, right_3: upper}"), std::string::npos) << low_text;
  EXPECT_EQ(pool::load_pool(dir.write("low.yaml", low_text), m).grasps[0].stops, low.grasps[0].stops);
}

TEST(PoolStops, TransposeMirrorsTheStops) {
  const model::HandModel m = test::stop_pinch_model();
  test::TempDir dir;
  const pool::Pool p = pool::load_pool(dir.write("in.yaml", test::stop_pinch_pool("    stops: {left_3: upper}\n")), m);
  const pool::Grasp t = pool::transpose_grasp(m, p.grasps[0]);
  ASSERT_EQ(t.stops.size(), 1u);
  EXPECT_EQ(t.stops[0], std::make_pair(m.joints[static_cast<std::size_t>(m.joint_index("right_3"))].dof, 1));
}

TEST(PoolStops, AnalyzeReportsTheLoadersWarningOnStderrAndInItsJson) {
  // The shipped gripper2f (upper limit 1.3): a joint at 1.3 with no stop.
  test::TempDir dir;
  const std::string pool = dir.write(
      "p.yaml", test::replace_once(test::stop_pinch_pool(""), "left_1: 0.0,", "left_1: 1.3,"));
  const std::string cmd = std::string(eigenhand::test::eigenhand_binary()) + " analyze --design " + test::data("designs/gripper2f") + " --pool " +
                          pool + " --json " + dir.file("a.json") + " -q 2> " + dir.file("err.txt");
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const std::string err = test::read_text(dir.file("err.txt"));
  const std::string want = "p.yaml:6: grasps[0].joints.left_1: grasp 'pinch': joint 'left_1' sits at its upper limit 1.3 with no "
                           "stop stated: analysed as a free joint (add `stops: {left_1: upper}` if it rests on the stop)";
  EXPECT_NE(err.find("warning: " + pool.substr(0, pool.size() - 6)), std::string::npos) << err;
  EXPECT_NE(err.find(want), std::string::npos) << err;
  const std::string json = test::read_text(dir.file("a.json"));
  EXPECT_NE(json.find("\"warnings\": [\n    \"" + pool.substr(0, pool.size() - 6) + want + "\"\n  ]"), std::string::npos) << json;
}
