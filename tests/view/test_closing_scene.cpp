// A closing of `simulate` read back (lib/render/closing_record) and drawn
// (lib/render/closing_scene), on gripper2f with a posture whose link poses are
// derived by hand from the URDF.
#include <gtest/gtest.h>

#include <cmath>

#include "lib/geometry/shapes.hpp"
#include "lib/io/input_error.hpp"
#include "lib/render/closing_record.hpp"
#include "lib/render/closing_scene.hpp"
#include "lib/render/scene_check.hpp"
#include "lib/render/scene_json.hpp"
#include "support/fixtures.hpp"
#include "support/temp_files.hpp"

namespace eigenhand {
namespace {

// left_1 at pi/2 (its axis is -z: the finger turns by -90 deg about z), every other joint 0;
// the object turned by +90 deg about z (w = cos 45 deg, z = sin 45 deg) at (0, 0.1, 0).
const char* const kClosing = R"({
  "design": "gripper2f", "object": "OBJECT", "outcome": "stable", "message": "",
  "object_pose": {"position": [0, 0.1, 0], "quaternion_wxyz": [0.7071067811865476, 0, 0, 0.7071067811865475]},
  "max_unbalance": 0.25, "final_unbalance": 0.0, "epsilon": null, "actuation": 1.0, "min_distance": 0.0001,
  "joints": {"left_1": 1.5707963267948966, "left_2": 0, "left_3": 0, "right_1": 0, "right_2": 0, "right_3": 0},
  "stops": {},
  "contacts": [{"link": "left_3", "position": [0.006, 0.01, 0], "normal": [1, 0, 0], "normal_force": 2.0},
               {"link": "palm", "position": [0.01, 0.01, 0], "normal": [0, 1, 0]}],
  "events": []
})";

// The joint columns in another order than the model's, to be matched by name.
const char* const kTrace =
    "step,actuation,tension,contacts,right_3,left_1,left_2,left_3,right_1,right_2\n"
    "0,0,0,0,0,0,0,0,0,0\n"
    "1,0.5,0.5,1,0.3,0.7,0,0,0,0\n"
    "2,1,1,2,0,1.5707963267948966,0,0,0,0\n";

int dof(const model::HandModel& m, const std::string& joint) {
  for (int d = 0; d < m.dofs(); ++d)
    if (m.joints[static_cast<std::size_t>(m.dof_joints[static_cast<std::size_t>(d)])].name == joint) return d;
  return -1;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const io::InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(ClosingRecord, ReadsThePostureByNameAndTheContacts) {
  const auto& m = test::gripper2f();
  test::TempDir t;
  const auto r = render::read_closing_json(t.write("c.json", kClosing), m, 0.7);
  EXPECT_EQ(r.outcome, "stable");
  EXPECT_DOUBLE_EQ(r.q[dof(m, "left_1")], M_PI / 2);
  EXPECT_EQ(r.q.cwiseAbs().sum(), M_PI / 2);
  ASSERT_EQ(r.contacts.size(), 2u);
  EXPECT_EQ(r.contacts[0].link, m.link_index("left_3"));
  EXPECT_EQ(r.contacts[1].friction, 0.7);
  EXPECT_EQ(r.normal_forces[0], 2.0);
  EXPECT_TRUE(std::isnan(r.normal_forces[1]));
  // epsilon is null, so it is left out; the others carry their units.
  std::vector<std::string> keys;
  for (const auto& [k, v] : r.numbers) keys.push_back(k);
  EXPECT_EQ(keys, (std::vector<std::string>{"max_unbalance_N", "final_unbalance_N", "actuation", "min_distance_m"}));

  const auto steps = render::read_closing_trace(t.write("t.csv", kTrace), m);
  ASSERT_EQ(steps.size(), 3u);
  EXPECT_EQ(steps[1].actuation, 0.5);
  EXPECT_EQ(steps[1].q[dof(m, "right_3")], 0.3);
  EXPECT_EQ(steps[1].q[dof(m, "left_1")], 0.7);
}

TEST(ClosingRecord, NamesTheFieldOrLineOfEachFault) {
  const auto& m = test::gripper2f();
  test::TempDir t;
  const std::string good = kClosing;
  EXPECT_EQ(error_of([&] {
              render::read_closing_json(t.write("a.json", test::replace_once(good, "\"palm\"", "\"thumb\"")), m, 0.5);
            }),
            t.file("a.json") + ": contacts[1].link: \"thumb\" is not a link of the design gripper2f");
  EXPECT_NE(error_of([&] {
              render::read_closing_json(t.write("b.json", test::replace_once(good, "\"right_3\": 0", "\"f1_1\": 0")), m, 0.5);
            }).find("joints.right_3: missing"),
            std::string::npos);
  const std::string trace = kTrace;
  EXPECT_EQ(error_of([&] { render::read_closing_trace(t.write("c.csv", test::replace_once(trace, "0.3,0.7", "0.3,x")), m); }),
            t.file("c.csv") + ":3: left_1: 'x' is not a finite number");
  EXPECT_NE(error_of([&] { render::read_closing_trace(t.write("d.csv", test::replace_once(trace, ",right_2\n", "\n")), m); })
                .rfind(t.file("d.csv") + ":1: header: 5 joint columns", 0),
            std::string::npos);
}

// The hand-derived scene: left_3's frame sits at (-0.03, 0, 0) + R(-90 deg) (0, 0.08, 0) = (0.05, 0, 0),
// so its contact (0.006, 0.01, 0) lands at (0.06, -0.006, 0) with the normal R(-90 deg) x = -y, and
// the 2 N normal force is (0, -2, 0). The object's x axis turns to +y.
TEST(ClosingScene, PlacesTheContactsForcesObjectAndSteps) {
  const auto& m = test::gripper2f();
  test::TempDir t;
  render::ClosingRecord r = render::read_closing_json(t.write("c.json", kClosing), m, 0.5);
  r.trace = render::read_closing_trace(t.write("t.csv", kTrace), m);
  const render::Scene s = render::closing_scene(m, geometry::box_mesh({0.02, 0.04, 0.06}), "box", r, 6);
  ASSERT_EQ(s.grasps.size(), 1u);
  const render::SceneGrasp& g = s.grasps[0];
  EXPECT_EQ(g.status, "stable");
  EXPECT_EQ(g.object, 0);
  EXPECT_EQ(s.objects[0].name, "box");
  EXPECT_LT((g.object_pose.linear() * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), 1e-12);
  EXPECT_LT((g.object_pose.translation() - Eigen::Vector3d(0, 0.1, 0)).norm(), 1e-15);
  ASSERT_EQ(g.contacts.size(), 2u);
  EXPECT_LT((g.contacts[0].point - Eigen::Vector3d(0.06, -0.006, 0)).norm(), 1e-12);
  EXPECT_LT((g.contacts[0].normal - Eigen::Vector3d(0, -1, 0)).norm(), 1e-12);
  ASSERT_TRUE(g.contacts[0].force.has_value());
  EXPECT_LT((*g.contacts[0].force - Eigen::Vector3d(0, -2, 0)).norm(), 1e-12);
  EXPECT_FALSE(g.contacts[1].force.has_value());
  EXPECT_EQ(g.contacts[1].cone.size(), 6u);
  EXPECT_FALSE(g.wrench.has_value());
  ASSERT_EQ(g.trace.size(), 3u);
  EXPECT_EQ(g.trace[1].t, 0.5);
  // The last step is the final posture: left_3 at (0.05, 0, 0).
  EXPECT_LT((g.trace[2].link_poses[static_cast<std::size_t>(m.link_index("left_3"))].translation() -
             Eigen::Vector3d(0.05, 0, 0)).norm(), 1e-12);
  EXPECT_NO_THROW(render::check_scene(render::scene_json(s), "scene"));
}

}  // namespace
}  // namespace eigenhand
