// The scene of a closing of `simulate` (lib/render/closing_scene), on gripper2f with a posture
// whose link poses are derived by hand from the URDF.
#include <gtest/gtest.h>

#include <cmath>

#include "lib/geometry/primitives.hpp"
#include "lib/model/link_shapes.hpp"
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
  "max_unbalance": 0.25, "final_unbalance": 0.0, "epsilon": 0.125, "actuation": 1.0, "min_distance": 0.0001,
  "joints": {"left_1": 1.5707963267948966, "left_2": 0, "left_3": 0, "right_1": 0, "right_2": 0, "right_3": 0},
  "stops": {},
  "contacts": [{"link": "left_3", "position": [0.006, 0.01, 0], "normal": [1, 0, 0], "normal_force": 2.0},
               {"link": "palm", "position": [0.01, 0.01, 0], "normal": [0, 1, 0]}],
  "events": []
})";

// The joint columns in another order than the model's, matched by name.
const char* const kTrace =
    "step,actuation,tension,contacts,right_3,left_1,left_2,left_3,right_1,right_2\n"
    "0,0,0,0,0,0,0,0,0,0\n"
    "1,0.5,0.5,1,0.3,0.7,0,0,0,0\n"
    "2,1,1,2,0,1.5707963267948966,0,0,0,0\n";

// left_3's frame sits at (-0.03, 0, 0) + R(-90 deg) (0, 0.08, 0) = (0.05, 0, 0), so its contact
// (0.006, 0.01, 0) lands at (0.06, -0.006, 0) with the normal R(-90 deg) x = -y. The palm's contact
// stays where it is. The object's x axis turns to +y; the status is the closing's outcome.
TEST(ClosingScene, PlacesTheContactsObjectAndSteps) {
  const auto& m = test::gripper2f();
  test::TempDir t;
  const auto closing = render::read_simulate_json(t.write("c.json", kClosing), m);
  const auto trace = render::read_trace_csv(t.write("t.csv", kTrace), m);
  analysis::EquilibriumSettings e;
  e.tendon_force = 1.0;
  const render::Scene s =
      render::closing_scene(m, model::load_link_meshes(m), geometry::box_mesh({0.02, 0.04, 0.06}), "box", closing, trace, e);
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
  EXPECT_LT((g.contacts[1].point - Eigen::Vector3d(0.01, 0.01, 0)).norm(), 1e-12);
  EXPECT_EQ(g.contacts[1].cone.size(), 8u);
  // A force the analysis found pushes into the object: never against the contact's normal.
  for (const auto& c : g.contacts)
    if (c.force) EXPECT_GE(c.force->dot(c.normal), -1e-9);
  bool has_epsilon = false;
  for (const auto& [k, v] : g.numbers) has_epsilon |= k == "closing_epsilon" && v == 0.125;
  EXPECT_TRUE(has_epsilon);
  ASSERT_EQ(g.trace.size(), 3u);
  EXPECT_EQ(g.trace[1].t, 0.5);
  // The last step is the final posture: left_3 at (0.05, 0, 0); the first, the open hand: (-0.03, 0.08, 0).
  const auto left_3 = static_cast<std::size_t>(m.link_index("left_3"));
  EXPECT_LT((g.trace[2].link_poses[left_3].translation() - Eigen::Vector3d(0.05, 0, 0)).norm(), 1e-12);
  EXPECT_LT((g.trace[0].link_poses[left_3].translation() - Eigen::Vector3d(-0.03, 0.08, 0)).norm(), 1e-12);
  EXPECT_NO_THROW(render::check_scene(render::scene_json(s), "scene"));
}

}  // namespace
}  // namespace eigenhand
