// Quasistatic closing (lib/sim/closing): free fingers against the analytic
// posture, no penetration, and enveloping grasps on the shipped gripper.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "lib/geometry/contact_patch.hpp"
#include "lib/model/link_shapes.hpp"
#include "lib/model/design_loader.hpp"
#include "lib/model/kinematics.hpp"
#include "lib/sim/candidates.hpp"
#include "lib/sim/closing.hpp"

#include <set>

namespace eigenhand::sim {
namespace {

struct Gripper {
  model::HandModel m = model::load_design(EIGENHAND_DATA_DIR "/designs/gripper2f/gripper2f.yaml");
  HandGeometry hand = make_hand_geometry(m, model::load_link_meshes(m));
  std::vector<double> values = m.parameter_values();
  void set(const std::string& name, double v) { values[static_cast<std::size_t>(m.parameter_index.at(name))] = v; }
};

Eigen::Isometry3d at(double x, double y, double z) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() << x, y, z;
  return T;
}

// gripper2f's closed form (conventions.md): k theta = s F (l cos(theta/2) + r sin(theta/2)).
double analytic_angle(double s, double F, double k, double l, double r) {
  double th = 0;
  for (int it = 0; it < 100; ++it) {
    const double f = k * th - s * F * (l * std::cos(th / 2) + r * std::sin(th / 2));
    const double df = k - s * F * (-0.5 * l * std::sin(th / 2) + 0.5 * r * std::cos(th / 2));
    th -= f / df;
  }
  return th;
}

// No link intersects the object or lies inside it, at posture q: FCL finds no
// surface crossing, and no vertex of a link is inside the solid cylinder of
// radius `radius` (the mesh's 64-gon is inscribed, so its apothem bounds the
// solid) and half-length `half` about the z axis of `pose` (a link wholly
// inside crosses no triangle, so the first check alone would miss it).
// Returns the smallest link-object distance found.
double expect_no_link_inside_cylinder(const model::HandModel& m, const HandGeometry& hand, const Eigen::VectorXd& q,
                                      const geometry::CollisionMesh& object, const Eigen::Isometry3d& pose,
                                      double radius, double half, int sides) {
  std::vector<Eigen::Isometry3d> poses;
  model::forward_kinematics(m, q, poses);
  const double apothem = radius * std::cos(M_PI / sides);
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t l = 0; l < m.links.size(); ++l) {
    if (hand.links[l].empty()) continue;
    const geometry::Proximity p = geometry::proximity(hand.links[l], poses[l], object, pose);
    EXPECT_FALSE(p.colliding) << m.links[l].name;
    nearest = std::min(nearest, p.distance);
    const geometry::Mesh& mesh = hand.links[l].mesh();
    for (int i = 0; i < mesh.vertex_count(); ++i) {
      const Eigen::Vector3d v = pose.inverse() * (poses[l] * Eigen::Vector3d(mesh.vertices.row(i).transpose()));
      const bool inside = v.head<2>().norm() < apothem - 1e-9 && std::abs(v.z()) < half - 1e-9;
      EXPECT_FALSE(inside) << m.links[l].name << " vertex " << i << " at " << v.transpose();
    }
  }
  return nearest;
}

TEST(Closing, FreeFingerFollowsTheAnalyticPostureAlongTheRamp) {
  Gripper g;
  const double k[3] = {0.010, 0.014, 0.020}, l[3] = {0.005, 0.003, -0.002};
  for (int i = 0; i < 3; ++i)
    for (const char* side : {"left", "right"}) {
      g.set(std::string("k_") + side + "_" + std::to_string(i + 1), k[i]);
      g.set(std::string("l_") + side + "_" + std::to_string(i + 1), l[i]);
    }
  const geometry::CollisionMesh far(geometry::box_mesh({0.01, 0.01, 0.01}));
  ClosingSettings st;
  st.trace = true;
  const ClosingResult r = simulate_closing(g.m, g.values, g.hand, far, at(0, 1.0, 0), {0, 1.0, 0}, st);
  EXPECT_EQ(r.status, ClosingStatus::no_contact) << r.message;
  ASSERT_GT(r.trace.size(), 10u);
  EXPECT_DOUBLE_EQ(r.trace.back().actuation, 1.0);
  double worst = 0;
  for (const ClosingStep& step : r.trace)
    for (int i = 0; i < 3; ++i) {
      const double th = analytic_angle(step.actuation, 1.0, k[i], l[i], 0.004);
      worst = std::max(worst, std::abs(step.q[g.m.joint_index("left_" + std::to_string(i + 1))] - th));
      worst = std::max(worst, std::abs(step.q[g.m.joint_index("right_" + std::to_string(i + 1))] - th));
    }
  EXPECT_LT(worst, 1e-9);
}

// The first contact event, found here without the closing: until a link
// touches, every joint follows its closed form (clamped to its limit), so the
// first actuation at which some link comes within the contact tolerance of
// the cylinder is a root of (smallest link distance at the analytic posture)
// - tolerance, bracketed on a grid along the ramp and bisected. The closing's
// conservative advancement reports the event at or after that root and
// before any link reaches the object (distance 0); the event's link is one
// that reaches the tolerance first, and its point lies on that link within
// the tolerance of the (true, round) cylinder. No link is inside the object
// at any accepted step of the closing.
TEST(Closing, FirstContactEventIsWhereTheAnalyticPostureFirstReachesTheTolerance) {
  Gripper g;
  const double k[3] = {0.010, 0.014, 0.020}, l[3] = {0.005, 0.003, -0.002};
  for (int i = 0; i < 3; ++i)
    for (const char* side : {"left", "right"}) {
      g.set(std::string("k_") + side + "_" + std::to_string(i + 1), k[i]);
      g.set(std::string("l_") + side + "_" + std::to_string(i + 1), l[i]);
    }
  const double radius = 0.02, cx = 0.0, cy = 0.06;
  const geometry::CollisionMesh cyl(geometry::cylinder_mesh(radius, 0.04, 64));
  const Eigen::Isometry3d pose = at(cx, cy, 0);
  ClosingSettings st;
  st.trace = true;
  const double tol = st.contact_tolerance;
  const double upper = 1.3;  // every joint's limit in the URDF
  auto posture = [&](double s) {
    Eigen::VectorXd q = Eigen::VectorXd::Zero(g.m.dofs());
    for (int i = 0; i < 3; ++i)
      for (const char* side : {"left_", "right_"})
        q[g.m.joint_index(side + std::to_string(i + 1))] = std::min(upper, analytic_angle(s, 1.0, k[i], l[i], 0.004));
    return q;
  };
  // Per link: distance to the object (0 when intersecting) at the analytic posture.
  auto distances = [&](double s) {
    std::vector<Eigen::Isometry3d> poses;
    model::forward_kinematics(g.m, posture(s), poses);
    std::vector<double> d(g.m.links.size(), std::numeric_limits<double>::infinity());
    for (std::size_t i = 0; i < d.size(); ++i) {
      if (g.hand.links[i].empty()) continue;
      const geometry::Proximity p = geometry::proximity(g.hand.links[i], poses[i], cyl, pose);
      d[i] = p.colliding ? 0.0 : p.distance;
    }
    return d;
  };
  auto smallest = [&](double s) {
    const auto d = distances(s);
    return *std::min_element(d.begin(), d.end());
  };
  // First s in [0, 1] with smallest(s) <= level: grid, then bisection.
  auto first_at = [&](double level) {
    double lo = 0, hi = -1;
    for (int i = 1; i <= 512 && hi < 0; ++i) {
      const double s = i / 512.0;
      if (smallest(s) <= level) hi = s; else lo = s;
    }
    EXPECT_GT(hi, 0) << "no link reaches " << level;
    for (int it = 0; it < 50; ++it) {
      const double mid = 0.5 * (lo + hi);
      (smallest(mid) <= level ? hi : lo) = mid;
    }
    return hi;
  };
  ASSERT_GT(smallest(0.0), tol);
  const double s_tol = first_at(tol), s_touch = first_at(0.0);
  ASSERT_LT(s_tol, s_touch);
  const ClosingResult r = simulate_closing(g.m, g.values, g.hand, cyl, pose, {cx, cy, 0}, st);
  ASSERT_FALSE(r.events.empty()) << to_string(r.status) << " " << r.message;
  const ContactEvent& e = r.events.front();
  std::printf("[ measured ] first event at s = %.9f on %s; tolerance reached at %.9f, object at %.9f\n", e.actuation,
              g.m.links[static_cast<std::size_t>(e.link)].name.c_str(), s_tol, s_touch);
  EXPECT_GE(e.actuation, s_tol - 1e-9);
  EXPECT_LT(e.actuation, s_touch);
  // The event's link is within the tolerance there, and it is one of the
  // links that reach the tolerance first (the two fingers are mirror images).
  const std::vector<double> at_event = distances(e.actuation);
  EXPECT_LE(at_event[static_cast<std::size_t>(e.link)], tol + 1e-12);
  EXPECT_GT(at_event[static_cast<std::size_t>(e.link)], 0.0);
  const std::vector<double> at_root = distances(s_tol + 1e-9);
  EXPECT_LE(at_root[static_cast<std::size_t>(e.link)], tol + 1e-9);
  // Its point: on the link at the analytic posture, within the tolerance of
  // the round cylinder (plus the 64-gon's sag r (1 - cos(pi / 64))), and
  // within both bodies' extent along the axis.
  std::vector<Eigen::Isometry3d> poses;
  model::forward_kinematics(g.m, posture(e.actuation), poses);
  EXPECT_LE(geometry::point_distance(g.hand.links[static_cast<std::size_t>(e.link)], poses[static_cast<std::size_t>(e.link)], e.point), 1e-9);
  const double radial = std::hypot(e.point.x() - cx, e.point.y() - cy);
  EXPECT_LE(std::abs(radial - radius), tol + radius * (1 - std::cos(M_PI / 64)) + 1e-12) << radial;
  EXPECT_LE(std::abs(e.point.z()), 0.02 + 1e-12);
  // The closing's posture at the event is the analytic one.
  bool found = false;
  for (const ClosingStep& step : r.trace) {
    if (step.actuation == e.actuation) {
      found = true;
      EXPECT_LT((step.q - posture(e.actuation)).cwiseAbs().maxCoeff(), 1e-9);
    }
    // No penetration at any accepted step, every link checked.
    SCOPED_TRACE(::testing::Message() << "step at s = " << step.actuation);
    expect_no_link_inside_cylinder(g.m, g.hand, step.q, cyl, pose, radius, 0.02, 64);
  }
  EXPECT_TRUE(found) << "no accepted step at the first event's actuation";
  for (const ContactEvent& ev : r.events)
    EXPECT_TRUE(std::any_of(r.trace.begin(), r.trace.end(), [&](const ClosingStep& s) { return s.actuation == ev.actuation; }))
        << ev.actuation;
}

// Over a grid of cylinder sizes and placements between the fingers: the
// closing never leaves a link inside the object, and every contact it reports
// lies within the contact tolerance of the object at the final posture.
TEST(Closing, NeverPenetratesAndContactsTouch) {
  Gripper g;
  ClosingSettings st;
  int closed = 0;
  for (const double radius : {0.015, 0.02, 0.022})
    for (const double y : {0.03, 0.045, 0.06, 0.08})
      for (const double x : {0.0, 0.004}) {
        const geometry::CollisionMesh cyl(geometry::cylinder_mesh(radius, 0.04, 64));
        const Eigen::Isometry3d pose = at(x, y, 0);
        const ClosingResult r = simulate_closing(g.m, g.values, g.hand, cyl, pose, {x, y, 0}, st);
        SCOPED_TRACE(::testing::Message() << "r " << radius << " at (" << x << ", " << y << "): " << to_string(r.status));
        ASSERT_NE(r.status, ClosingStatus::solver_failure) << r.message;
        ASSERT_NE(r.status, ClosingStatus::step_limit);
        if (r.status == ClosingStatus::initial_collision) continue;
        ++closed;
        // Every link, touching or not, ends outside the object; the smallest
        // distance the closing reports is the one measured here.
        const double nearest = expect_no_link_inside_cylinder(g.m, g.hand, r.q, cyl, pose, radius, 0.02, 64);
        EXPECT_NEAR(r.min_distance, nearest, 1e-12);
        ASSERT_FALSE(r.contacts.empty());
        std::vector<Eigen::Isometry3d> poses;
        model::forward_kinematics(g.m, r.q, poses);
        for (const pool::Contact& c : r.contacts) {
          const geometry::Proximity p = geometry::proximity(g.hand.links[c.link], poses[c.link], cyl, pose);
          EXPECT_FALSE(p.colliding);
          EXPECT_LE(p.distance, st.contact_tolerance);
          // Each point of the contact region lies on the link within the patch band of the object.
          const Eigen::Vector3d w = poses[c.link] * c.position;
          EXPECT_LE(geometry::point_distance(cyl, pose, w), 2 * st.contact_tolerance);
          EXPECT_LE(geometry::point_distance(g.hand.links[c.link], poses[c.link], w), 1e-9);
          EXPECT_NEAR(c.normal.norm(), 1.0, 1e-12);
        }
      }
  EXPECT_GE(closed, 16);
}

}  // namespace
}  // namespace eigenhand::sim

namespace eigenhand::sim {
namespace {

struct Sdm {
  model::HandModel m = model::load_design(EIGENHAND_DATA_DIR "/designs/sdm4f");
  HandGeometry hand = make_hand_geometry(m, model::load_link_meshes(m));
};

// The shipped cylinder (r 35 mm) lying across the palm, centred: the four
// fingers close on it and, with the palm, hold it (thesis Figure 6.3, bottom row).
TEST(ClosingSdm4f, CentredCylinderIsEnvelopedAndStable) {
  Sdm h;
  const geometry::CollisionMesh cyl(geometry::load_mesh(EIGENHAND_DATA_DIR "/pools/objects/cylinder.obj"));
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.rotate(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()));
  pose.pretranslate(Eigen::Vector3d(0, 0, 0.035 + 5e-5));  // resting on the palm, within the tolerance
  ClosingSettings st;
  const ClosingResult r = simulate_closing(h.m, h.m.parameter_values(), h.hand, cyl, pose, pose.translation(), st);
  EXPECT_EQ(r.status, ClosingStatus::stable) << to_string(r.status) << " " << r.message;
  // Every finger touches it, and so does the palm.
  std::set<std::string> links;
  for (const auto& c : r.contacts) links.insert(h.m.links[c.link].name.substr(0, 2));
  for (const char* f : {"f1", "f2", "f3", "f4", "pa"}) EXPECT_TRUE(links.count(f)) << f;
  EXPECT_GE(r.epsilon, st.min_epsilon);
  // No link (palm included) ends inside the cylinder (r 35 mm, h 120 mm, 64 sides).
  const double nearest = expect_no_link_inside_cylinder(h.m, h.hand, r.q, cyl, pose, 0.035, 0.06, 64);
  EXPECT_NEAR(r.min_distance, nearest, 1e-12);
  // By symmetry the four fingers end at the same posture (1e-9 rad).
  for (const char* k : {"_1", "_2"})
    for (const char* f : {"f2", "f3", "f4"})
      EXPECT_NEAR(r.q[h.m.joint_index(std::string(f) + k)], r.q[h.m.joint_index(std::string("f1") + k)], 1e-9);
}

// Loads on the final grasp of the centred cylinder (its axis along y), each
// through the cylinder's centre: a push into the palm (-z) of any size is
// met by the palm, which no joint limits; a pull along the axis is met by
// friction alone, at most mu times the total normal force, so a load beyond
// it is left over at least by the excess; no load is the final QP itself.
TEST(ClosingSdm4f, LoadsOnTheFinalGraspAreHeldUpToWhatFrictionAndThePalmGive) {
  Sdm h;
  const geometry::CollisionMesh cyl(geometry::load_mesh(EIGENHAND_DATA_DIR "/pools/objects/cylinder.obj"));
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.rotate(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()));
  pose.pretranslate(Eigen::Vector3d(0, 0, 0.035 + 5e-5));
  ClosingSettings st;
  const double heavy = 2.3;  // N: a solid cylinder of 500 kg/m^3
  st.loads = {ObjectLoad{}, ObjectLoad{Eigen::Vector3d(0, 0, -10.0), Eigen::Vector3d::Zero()},
              ObjectLoad{Eigen::Vector3d(0, heavy, 0), Eigen::Vector3d::Zero()},
              ObjectLoad{Eigen::Vector3d(0, -heavy, 0), Eigen::Vector3d::Zero()}};
  const ClosingResult r = simulate_closing(h.m, h.m.parameter_values(), h.hand, cyl, pose, pose.translation(), st);
  ASSERT_EQ(r.status, ClosingStatus::stable) << r.message;
  ASSERT_EQ(r.load_qp.size(), 4u);
  EXPECT_EQ(r.load_qp[0].status, r.final_qp.status);
  // (warm-started at the final QP's optimum: the same leftover up to rounding)
  EXPECT_NEAR(r.load_qp[0].unbalanced, r.final_qp.unbalanced, 1e-12);
  EXPECT_EQ(r.load_qp[1].status, analysis::GraspStatus::stable) << r.load_qp[1].unbalanced;
  EXPECT_GT(r.load_qp[1].total_normal_force, 10.0);  // the palm pushes back
  const double friction = st.friction * r.final_qp.total_normal_force;
  ASSERT_LT(friction, heavy);
  for (int k : {2, 3}) {
    EXPECT_EQ(r.load_qp[static_cast<std::size_t>(k)].status, analysis::GraspStatus::unbalanced);
    EXPECT_GE(r.load_qp[static_cast<std::size_t>(k)].unbalanced, heavy - st.friction * r.load_qp[static_cast<std::size_t>(k)].total_normal_force - 1e-9);
  }
  // Capacities: the palm takes any push (the limit), and along the axis the
  // grasp carries at most what friction gives, mu * sum(nu) < 2.3 N; the
  // multiple found is balanced (checked by a loaded QP at it) and the next
  // step up is not.
  ClosingSettings cap = st;
  cap.loads.clear();
  cap.capacity_loads = {ObjectLoad{Eigen::Vector3d(0, 0, -1.0), Eigen::Vector3d::Zero()},
                        ObjectLoad{Eigen::Vector3d(0, 1.0, 0), Eigen::Vector3d::Zero()}};
  cap.capacity_limit = 64;
  cap.capacity_tolerance = 1e-3;
  const ClosingResult c = simulate_closing(h.m, h.m.parameter_values(), h.hand, cyl, pose, pose.translation(), cap);
  ASSERT_EQ(c.load_capacity.size(), 2u);
  EXPECT_EQ(c.load_capacity[0].multiple, 64.0);
  const double axis = c.load_capacity[1].multiple;
  EXPECT_GT(axis, 0.0);
  EXPECT_LE(axis, friction * (1 + 1e-9));
  for (const double f : {axis, axis * (1 + 2e-3)}) {
    ClosingSettings at = st;
    at.loads = {ObjectLoad{Eigen::Vector3d(0, f, 0), Eigen::Vector3d::Zero()}};
    const ClosingResult x = simulate_closing(h.m, h.m.parameter_values(), h.hand, cyl, pose, pose.translation(), at);
    EXPECT_EQ(x.load_qp.at(0).status, f == axis ? analysis::GraspStatus::stable : analysis::GraspStatus::unbalanced) << f;
  }
  // A closing that never reaches a feasible final QP runs no loads.
  ClosingSettings none = st;
  none.capacity_loads = cap.capacity_loads;
  const ClosingResult miss = simulate_closing(h.m, h.m.parameter_values(), h.hand, cyl,
                                              Eigen::Translation3d(0, 0, 1.0) * pose, Eigen::Vector3d(0, 0, 1.035), none);
  EXPECT_EQ(miss.status, ClosingStatus::no_contact);
  EXPECT_TRUE(miss.load_qp.empty());
  EXPECT_TRUE(miss.load_capacity.empty());
  // Non-finite loads are refused.
  none.loads[1].force.x() = std::nan("");
  EXPECT_FALSE(none.IsValid(nullptr));
}

// The closing is homogeneous in the actuation: twice the tendon force on
// twice as stiff springs gives every free posture, hence every contact event
// and the final grasp, as before (theta = rest + delta a / k), with contact
// forces and what friction carries doubled. So a design scaled this way is
// the shipped one for the unloaded verdict and half the object's weight for
// the loaded one (validate's 10 N hand, README "Dynamic validation").
TEST(ClosingSdm4f, TwiceTheTendonForceOnTwiceAsStiffSpringsClosesAlikeAndCarriesTwice) {
  Sdm h;
  const model::HandModel strong =
      model::load_design(EIGENHAND_DATA_DIR "/designs/sdm4f", {{"tendon_force", 10.0}, {"k_prox", 0.05}});
  ASSERT_EQ(strong.actuators.at(0).force, 10.0);
  ASSERT_EQ(h.m.actuators.at(0).force, 5.0);
  const geometry::CollisionMesh cyl(geometry::load_mesh(EIGENHAND_DATA_DIR "/pools/objects/cylinder.obj"));
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.rotate(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()));
  pose.pretranslate(Eigen::Vector3d(0, 0, 0.035 + 5e-5));
  ClosingSettings st;
  st.capacity_loads = {ObjectLoad{Eigen::Vector3d(0, 1.0, 0), Eigen::Vector3d::Zero()}};
  st.capacity_limit = 64;
  st.capacity_tolerance = 1e-4;
  const ClosingResult a = simulate_closing(h.m, h.m.parameter_values(), h.hand, cyl, pose, pose.translation(), st);
  const ClosingResult b = simulate_closing(strong, strong.parameter_values(), h.hand, cyl, pose, pose.translation(), st);
  ASSERT_EQ(a.status, ClosingStatus::stable) << a.message;
  ASSERT_EQ(b.status, a.status) << b.message;
  EXPECT_LT((a.q - b.q).cwiseAbs().maxCoeff(), 1e-9);
  ASSERT_EQ(a.events.size(), b.events.size());
  for (std::size_t i = 0; i < a.events.size(); ++i) {
    EXPECT_EQ(a.events[i].link, b.events[i].link);
    EXPECT_NEAR(a.events[i].actuation, b.events[i].actuation, 1e-12);
  }
  EXPECT_EQ(a.contacts.size(), b.contacts.size());
  EXPECT_NEAR(a.epsilon, b.epsilon, 1e-9);
  EXPECT_NEAR(b.final_qp.total_normal_force, 2 * a.final_qp.total_normal_force, 1e-6 * a.final_qp.total_normal_force);
  ASSERT_EQ(a.load_capacity.size(), 1u);
  ASSERT_EQ(b.load_capacity.size(), 1u);
  EXPECT_GT(a.load_capacity[0].multiple, 0.0);
  EXPECT_NEAR(b.load_capacity[0].multiple, 2 * a.load_capacity[0].multiple, 1e-3 * a.load_capacity[0].multiple);
}

// A wall just in front of the fingertips at rest (within the contact
// tolerance): flexion curls the tips away from it, so no link stops on it and
// every finger ends where a free finger does (README closed form: proximal
// rest + 1.6 rad, distal on its limit). A link within the tolerance touches
// only when its motion presses into the object.
TEST(ClosingSdm4f, FingertipsCurlingAwayFromAWallDoNotStop) {
  Sdm h;
  const std::vector<double> values = h.m.parameter_values();
  const model::ResolvedActuation act = model::resolve_actuation(h.m, values);
  std::vector<Eigen::Isometry3d> poses;
  model::forward_kinematics(h.m, act.rest, poses);
  double top = -1;
  for (std::size_t l = 0; l < h.m.links.size(); ++l) {
    const geometry::Mesh& mesh = h.hand.links[l].mesh();
    for (int i = 0; i < mesh.vertex_count(); ++i)
      top = std::max(top, (poses[l] * Eigen::Vector3d(mesh.vertices.row(i).transpose())).z());
  }
  const geometry::CollisionMesh wall(geometry::box_mesh(Eigen::Vector3d(0.4, 0.4, 0.02)));
  ClosingSettings st;
  const Eigen::Isometry3d pose = at(0, 0, top + 0.01 + 0.5 * st.contact_tolerance);
  const ClosingResult r = simulate_closing(h.m, values, h.hand, wall, pose, pose.translation(), st);
  EXPECT_EQ(r.status, ClosingStatus::no_contact) << to_string(r.status) << " " << r.message;
  EXPECT_TRUE(r.events.empty());
  EXPECT_DOUBLE_EQ(r.actuation, 1.0);
  for (const char* f : {"f1", "f2", "f3", "f4"}) {
    EXPECT_NEAR(r.q[h.m.joint_index(std::string(f) + "_1")], -0.436332 + 1.6, 1e-9) << f;
    EXPECT_DOUBLE_EQ(r.q[h.m.joint_index(std::string(f) + "_2")], 1.6) << f;
  }
  EXPECT_GT(r.min_distance, st.contact_tolerance);
}

// The mug approached from its handle's side, not centred (3 cm off its axis
// across the closing direction), with the handle inside the finger span
// (thesis Figure 6.3, top row): the grasp does not hold.
TEST(ClosingSdm4f, MugWithTheHandleInsideTheFingerSpanIsNotStable) {
  Sdm h;
  const geometry::CollisionMesh mug(geometry::load_mesh(EIGENHAND_DATA_DIR "/pools/objects/mug.obj"));
  CandidateSettings s;
  s.count = 96;
  const HandAxes axes = infer_hand_axes(h.m, h.m.parameter_values(), h.hand, s);
  EXPECT_EQ(axes.approach, Eigen::Vector3d::UnitZ());
  const auto starts = candidate_poses(mug.mesh(), axes, s);
  const CandidatePose& c = starts[38];  // approach -x (from the handle's side), 0.75 half-widths off centre
  ASSERT_EQ(c.axis, 0);
  ASSERT_EQ(c.sign, -1);
  ASSERT_EQ(c.roll, 0);
  ASSERT_DOUBLE_EQ(c.u, -0.75);
  const CandidateResult r = run_candidate(h.m, h.m.parameter_values(), h.hand, mug, axes, c, s);
  ASSERT_FALSE(r.miss);
  // A verdict on the grasp, not a failure to reach one: the hand touches the
  // mug and the closing ends on an instability of the contact forces.
  const ClosingStatus v = r.closing.status;
  EXPECT_TRUE(v == ClosingStatus::unbalanced || v == ClosingStatus::slip || v == ClosingStatus::closing_slip ||
              v == ClosingStatus::closing_unbalanced || v == ClosingStatus::low_epsilon)
      << to_string(v) << " " << r.closing.message;
  EXPECT_FALSE(r.closing.contacts.empty());
}

// hold_object: a contact event with infeasible forces stops only the
// touching link's joints. Closings that no event ended are the same either
// way; those a slipping event ended go on and gather at least as many
// contacts, and none ends in closing_slip or closing_unbalanced.
TEST(ClosingSdm4f, HoldingTheObjectLetsTheOtherLinksCloseOn) {
  Sdm h;
  const geometry::CollisionMesh mug(geometry::load_mesh(EIGENHAND_DATA_DIR "/pools/objects/mug.obj"));
  CandidateSettings s;
  s.count = 24;
  const auto plain = run_candidates(h.m, h.m.parameter_values(), h.hand, mug, s);
  s.closing.hold_object = true;
  const auto held = run_candidates(h.m, h.m.parameter_values(), h.hand, mug, s);
  ASSERT_EQ(plain.size(), held.size());
  int ended_by_an_event = 0;
  for (std::size_t k = 0; k < plain.size(); ++k) {
    if (plain[k].miss) continue;
    const ClosingResult &a = plain[k].closing, &b = held[k].closing;
    EXPECT_NE(b.status, ClosingStatus::closing_slip) << k;
    EXPECT_NE(b.status, ClosingStatus::closing_unbalanced) << k;
    if (a.status == ClosingStatus::closing_slip || a.status == ClosingStatus::closing_unbalanced) {
      ++ended_by_an_event;
      EXPECT_GE(b.contacts.size(), a.contacts.size()) << k;
      EXPECT_GE(b.actuation, a.actuation) << k;
    } else {
      EXPECT_EQ(b.status, a.status) << k;
      EXPECT_EQ(b.q, a.q) << k;
      EXPECT_EQ(b.contacts.size(), a.contacts.size()) << k;
    }
  }
  EXPECT_GT(ended_by_an_event, 0);  // the comparison includes closings an event ended
}

}  // namespace
}  // namespace eigenhand::sim
