// Transposes, the pool writer, form closure, the shipped household pool and
// the pool command.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>
#include <tuple>

#include "lib/analysis/form_closure.hpp"
#include "lib/blocks/grasp_blocks.hpp"
#include "lib/io/input_error.hpp"
#include "lib/model/kinematics.hpp"
#include "lib/pool/planar_builder.hpp"
#include "lib/pool/pool_writer.hpp"
#include "lib/pool/transpose.hpp"
#include "tests/support/fixtures.hpp"
#include "tests/support/run_command.hpp"
#include "tests/support/temp_files.hpp"

using namespace eigenhand;
#include "tests/pool/planar_fixtures.hpp"

using namespace eigenhand::test::planar;

// ---------------------------------------------------------------------------
// Transposes

namespace {

void expect_same_grasp(const pool::Grasp& a, const pool::Grasp& b, double tol, bool ids = true) {
  if (ids) {
    EXPECT_EQ(a.id, b.id);
  }
  EXPECT_EQ(a.object, b.object);
  ASSERT_EQ(a.q.size(), b.q.size());
  EXPECT_LE((a.q - b.q).cwiseAbs().maxCoeff(), tol);
  EXPECT_LE((a.object_origin - b.object_origin).cwiseAbs().maxCoeff(), tol);
  ASSERT_EQ(a.contacts.size(), b.contacts.size());
  // As sets: the transpose of a symmetric grasp lists the right finger first.
  std::vector<bool> used(b.contacts.size(), false);
  for (const auto& c : a.contacts) {
    bool found = false;
    for (std::size_t j = 0; j < b.contacts.size() && !found; ++j) {
      const auto& d = b.contacts[j];
      if (used[j] || d.link != c.link || (c.position - d.position).cwiseAbs().maxCoeff() > tol ||
          (c.normal - d.normal).cwiseAbs().maxCoeff() > tol || c.friction != d.friction || c.model != d.model ||
          c.torsion != d.torsion)
        continue;
      used[j] = found = true;
    }
    EXPECT_TRUE(found) << "contact on " << M().links[static_cast<std::size_t>(c.link)].name << " at " << c.position.transpose();
  }
}

}  // namespace

TEST(Transpose, TwiceIsTheOriginalAndASymmetricGraspIsItsOwnTranspose) {
  const auto map = pool::transpose_map(M());
  // Asymmetric: an egg off-centre and tilted.
  pool::PlanarObject egg;
  egg.name = "egg";
  egg.shape.kind = pool::PlanarShapeKind::ellipse;
  egg.shape.width = 0.043;
  egg.shape.height = 0.057;
  const auto g = close_on(egg, at(0.0, 0.07, 0.3));
  ASSERT_TRUE(g.closed) << g.reason;
  const pool::Grasp t = pool::transpose_grasp(map, g.grasp);
  EXPECT_EQ(t.id, "egg-01-T");
  EXPECT_EQ(t.q[dof("right_1")], g.grasp.q[dof("left_1")]);
  EXPECT_EQ(t.q[dof("left_3")], g.grasp.q[dof("right_3")]);
  EXPECT_NE(t.q[dof("left_1")], g.grasp.q[dof("left_1")]);  // really asymmetric
  const pool::Grasp tt = pool::transpose_grasp(map, t);
  EXPECT_EQ(tt.id, g.grasp.id);
  expect_same_grasp(tt, g.grasp, 1e-12);
  for (std::size_t i = 0; i < tt.contacts.size(); ++i) EXPECT_EQ(tt.contacts[i].link, g.grasp.contacts[i].link);

  // In the base frame the transpose is the original turned 180 degrees about y.
  std::vector<Eigen::Isometry3d> p, pt;
  model::forward_kinematics(M(), g.grasp.q, p);
  model::forward_kinematics(M(), t.q, pt);
  for (std::size_t i = 0; i < t.contacts.size(); ++i) {
    const auto& c = g.grasp.contacts[i];
    const auto& d = t.contacts[i];
    const Eigen::Vector3d a = p[static_cast<std::size_t>(c.link)] * c.position, b = pt[static_cast<std::size_t>(d.link)] * d.position;
    EXPECT_LE((b - Eigen::Vector3d(-a.x(), a.y(), -a.z())).norm(), 1e-15);
    const Eigen::Vector3d na = p[static_cast<std::size_t>(c.link)].linear() * c.normal;
    const Eigen::Vector3d nb = pt[static_cast<std::size_t>(d.link)].linear() * d.normal;
    EXPECT_LE((nb - Eigen::Vector3d(-na.x(), na.y(), -na.z())).norm(), 1e-15);
  }
  EXPECT_EQ(t.object_origin, Eigen::Vector3d(0.0, 0.07, 0.0));
  double r0 = 0, r1 = 0;
  EXPECT_TRUE(equilibrium_feasible(g.grasp, &r0));
  EXPECT_TRUE(equilibrium_feasible(t, &r1));

  // Symmetric: a cork centred between the fingers, with a palm contact too.
  for (const auto& [o, pl] : {std::pair{circle(0.0115, "cork"), at(0.0, 0.1)}, std::pair{circle(0.04, "mug"), [] {
                                auto q = on_palm(0.0);
                                q.start[""] = {-0.9, 0.0, 0.0};
                                return q;
                              }()}}) {
    const auto s = close_on(o, pl);
    ASSERT_TRUE(s.closed) << s.reason;
    const pool::Grasp st = pool::transpose_grasp(map, s.grasp);
    EXPECT_EQ(st.id, s.grasp.id + "-T");
    expect_same_grasp(st, s.grasp, 1e-10, /*ids=*/false);
  }
}

TEST(Transpose, DesignsWithoutLeftRightPairsAreRefused) {
  model::HandModel m = M();
  m.links[static_cast<std::size_t>(m.link_index("right_2"))].name = "thumb_2";
  EXPECT_THROW(pool::transpose_map(m), std::invalid_argument);
  model::HandModel m2 = M();
  m2.joints[static_cast<std::size_t>(m2.joint_index("left_3"))].upper = 1.2;
  EXPECT_THROW(pool::transpose_map(m2), std::invalid_argument);
  model::HandModel m3 = M();
  m3.joints[static_cast<std::size_t>(m3.joint_index("right_2"))].origin.translation().y() = 0.05;
  EXPECT_THROW(pool::transpose_map(m3), std::invalid_argument);
}

// ---------------------------------------------------------------------------
// Writer

TEST(PoolWriter, RoundTripsExactlyAndDeterministically) {
  test::TempDir dir;
  pool::Pool p;
  p.design = "gripper2f";
  p.friction_edges = 6;
  const auto a = close_on(circle(0.0115, "cork"), at(0.004, 0.1));
  ASSERT_TRUE(a.closed);
  p.grasps.push_back(a.grasp);
  p.grasps.push_back(pool::transpose_grasp(M(), a.grasp));
  pool::Grasp odd;
  odd.id = "odd: id #1";  // needs quoting
  odd.object = "true";   // a YAML keyword
  odd.q = Eigen::VectorXd::Zero(6);
  odd.q << 1.0 / 3.0, -0.0, 1e-7, 1.3, -1.0, 0.1 + 0.2;
  odd.object_origin = Eigen::Vector3d(-1e-300, 0.07, 2.5e-17);
  odd.object_radius = 0.0123456789012345;
  odd.object_mass = 0.1 + 0.2;  // kg, not a short decimal
  pool::Contact c;
  c.link = 0;
  c.position = Eigen::Vector3d(std::nextafter(0.01, 1.0), 0.0, 0.0);
  c.normal = Eigen::Vector3d(0.6, 0.8, 0.0);
  c.friction = 0.3;
  c.model = model::ContactModel::pcwf;
  odd.contacts.push_back(c);
  p.grasps.push_back(odd);

  const std::string text = pool::render_pool(p, M(), {"a header\nwith two lines", {"first", "", "third"}});
  EXPECT_EQ(text, pool::render_pool(p, M(), {"a header\nwith two lines", {"first", "", "third"}}));
  EXPECT_EQ(text.rfind("# a header\n# with two lines\nformat: eigenhand-pool/1\n", 0), 0u) << text;
  EXPECT_NE(text.find("joints: {left_1: "), std::string::npos);
  for (const char* neg0 : {"-0.0,", "-0.0]", "-0.0}"}) EXPECT_EQ(text.find(neg0), std::string::npos) << "negative zero written";
  const std::string path = dir.file("pool.yaml");
  pool::write_pool(path, p, M(), {"a header\nwith two lines", {"first", "", "third"}});
  EXPECT_EQ(test::read_text(path), text);

  const pool::Pool back = pool::load_pool(path, M());
  EXPECT_EQ(back.design, p.design);
  EXPECT_EQ(back.friction_edges, 6);
  ASSERT_EQ(back.grasps.size(), p.grasps.size());
  for (std::size_t i = 0; i < p.grasps.size(); ++i) {
    const auto& x = p.grasps[i];
    const auto& y = back.grasps[i];
    EXPECT_EQ(x.id, y.id);
    EXPECT_EQ(x.object, y.object);
    EXPECT_EQ(x.q, y.q) << x.id;  // bit for bit
    EXPECT_EQ(x.object_origin, y.object_origin);
    EXPECT_EQ(x.object_radius, y.object_radius);
    EXPECT_EQ(x.object_mass, y.object_mass);
    ASSERT_EQ(x.contacts.size(), y.contacts.size());
    for (std::size_t j = 0; j < x.contacts.size(); ++j) {
      EXPECT_EQ(x.contacts[j].link, y.contacts[j].link);
      EXPECT_EQ(x.contacts[j].position, y.contacts[j].position);
      EXPECT_EQ(x.contacts[j].normal, y.contacts[j].normal);
      EXPECT_EQ(x.contacts[j].friction, y.contacts[j].friction);
      EXPECT_EQ(x.contacts[j].model, y.contacts[j].model);
      EXPECT_EQ(x.contacts[j].torsion, y.contacts[j].torsion);
    }
  }
  // Rendering what was read gives the same bytes again.
  EXPECT_EQ(pool::render_pool(back, M(), {"a header\nwith two lines", {"first", "", "third"}}), text);
  EXPECT_EQ(pool::format_number(1.0 / 3.0), "0.3333333333333333");
  EXPECT_EQ(pool::format_number(-0.0), "0.0");
  EXPECT_EQ(pool::format_number(2.0), "2.0");
}

// ---------------------------------------------------------------------------
// Form closure

namespace {

pool::Grasp two_tip_contacts(double y_left, double y_right, double mu, model::ContactModel cm) {
  pool::Grasp g;
  g.id = "pinch";
  g.object = "test";
  g.q = Eigen::VectorXd::Zero(6);  // straight fingers: normals along +-x in the base frame
  g.object_origin = Eigen::Vector3d(0.0, 0.08 + 0.5 * (y_left + y_right), 0.0);
  for (const auto& [name, y, sx] : {std::tuple{"left_3", y_left, 1.0}, std::tuple{"right_3", y_right, -1.0}}) {
    pool::Contact c;
    c.link = link(name);
    c.position = Eigen::Vector3d(0.006 * sx, y, 0.0);
    c.normal = Eigen::Vector3d(sx, 0.0, 0.0);
    c.friction = mu;
    c.model = cm;
    c.torsion = cm == model::ContactModel::soft ? 0.002 : 0.0;
    g.contacts.push_back(c);
  }
  return g;
}

}  // namespace

TEST(EquilibriumFeasibility, AntipodalPinchBalancesAndAnOffsetFrictionlessOneDoesNot) {
  double r = -1;
  // Symmetric pinch along the line between the contacts, friction 0.8: the
  // two normal forces cancel.
  EXPECT_TRUE(equilibrium_feasible(two_tip_contacts(0.02, 0.02, 0.8, model::ContactModel::soft), &r));
  EXPECT_LE(r, analysis::kEquilibriumFeasibilityTolerance);
  EXPECT_TRUE(equilibrium_feasible(two_tip_contacts(0.02, 0.02, 0.0, model::ContactModel::pcwf), &r));
  EXPECT_LE(r, 1e-12);
  // Friction 0, contacts 10 mm apart in height: equal and opposite normal
  // forces leave a couple about z, unequal ones a net force: never zero.
  EXPECT_FALSE(equilibrium_feasible(two_tip_contacts(0.02, 0.03, 0.0, model::ContactModel::soft), &r));
  EXPECT_GT(r, 1e-3);
  EXPECT_FALSE(equilibrium_feasible(two_tip_contacts(0.02, 0.03, 0.0, model::ContactModel::pcwf), &r));
  EXPECT_GT(r, 1e-3);
  // With friction the same offset pinch closes again once the line between
  // the contacts (48 mm apart across, 10 mm in height: atan(10/48) = 11.8
  // degrees off the normals) lies inside the friction cones: mu >= 0.208.
  EXPECT_FALSE(equilibrium_feasible(two_tip_contacts(0.02, 0.03, 0.15, model::ContactModel::pcwf), &r));
  EXPECT_GT(r, 1e-4);
  EXPECT_TRUE(equilibrium_feasible(two_tip_contacts(0.02, 0.03, 0.25, model::ContactModel::pcwf), &r));
  EXPECT_LE(r, analysis::kEquilibriumFeasibilityTolerance);
  EXPECT_TRUE(equilibrium_feasible(two_tip_contacts(0.02, 0.03, 0.8, model::ContactModel::soft), &r));
  // No contacts at all: nothing to close.
  pool::Grasp none = two_tip_contacts(0.02, 0.02, 0.8, model::ContactModel::pcwf);
  none.contacts.clear();
  EXPECT_FALSE(equilibrium_feasible(none, &r));
}

// Form closure proper (GWS: every wrench on the object resisted) is
// stronger. Two antipodal contacts balance each other whatever the contact
// model, but: without friction nothing resists a push across the pinch
// line; point contacts with friction resist no torque about that line (the
// wrench set spans 5 of 6 dimensions); soft fingers add torsion about the
// line, which closes the pinch.
TEST(FormClosure, OnlyTheSoftFrictionalAntipodalPinchIsFormClosedInTheGwsSense) {
  const pool::Grasp frictionless = two_tip_contacts(0.02, 0.02, 0.0, model::ContactModel::pcwf);
  const pool::Grasp point = two_tip_contacts(0.02, 0.02, 0.8, model::ContactModel::pcwf);
  const pool::Grasp soft = two_tip_contacts(0.02, 0.02, 0.8, model::ContactModel::soft);
  for (const pool::Grasp* g : {&frictionless, &point, &soft}) EXPECT_TRUE(equilibrium_feasible(*g));
  double eps = -1;
  EXPECT_FALSE(gws_form_closed(frictionless, &eps));
  EXPECT_LE(eps, 0.0);
  EXPECT_FALSE(gws_form_closed(point, &eps));
  EXPECT_LE(eps, 0.0);
  EXPECT_TRUE(gws_form_closed(soft, &eps));
  EXPECT_GT(eps, 0.0);
}

// ---------------------------------------------------------------------------
// The shipped pool and its objects

TEST(ShippedPool, HouseholdPoolIsUpToDateAndFormClosed) {
  const std::string objects_file = test::data("pools/objects/household-2f.yaml");
  const pool::Pool shipped = pool::load_pool(test::data("pools/household-2f.yaml"), M());
  const auto objects = pool::load_planar_objects(objects_file);
  EXPECT_GE(objects.objects.size(), 15u);
  const auto built = pool::build_planar_grasps(M(), objects);
  std::vector<pool::Grasp> kept;
  for (const auto& g : built)
    if (g.closed && equilibrium_feasible(g.grasp)) kept.push_back(g.grasp);
  ASSERT_EQ(kept.size(), shipped.grasps.size()) << "regenerate pools/household-2f.yaml (see pools/README.md)";
  EXPECT_GE(shipped.grasps.size(), 70u);
  int pinch = 0, envelope = 0, palm = 0;
  std::set<std::string> names;
  for (std::size_t i = 0; i < kept.size(); ++i) {
    expect_same_grasp(shipped.grasps[i], kept[i], 0.0);
    // Kept for balancing, and form-closed in the GWS sense as well.
    double eps = 0;
    EXPECT_TRUE(gws_form_closed(shipped.grasps[i], &eps)) << shipped.grasps[i].id << " epsilon " << eps;
    bool only_tips = true, on_palm = false;
    for (const auto& c : shipped.grasps[i].contacts) {
      const std::string& n = M().links[static_cast<std::size_t>(c.link)].name;
      on_palm = on_palm || c.link == 0;
      only_tips = only_tips && (c.link == 0 || n.back() == '3');
    }
    (only_tips ? pinch : envelope) += 1;
    palm += on_palm;
    names.insert(shipped.grasps[i].object);
  }
  EXPECT_GE(names.size(), 15u);
  EXPECT_GE(pinch, 20);
  EXPECT_GE(envelope, 20);
  EXPECT_GE(palm, 10);
  EXPECT_GE(static_cast<int>(kept.size()) - palm, 10);
}

// ---------------------------------------------------------------------------
// The command line (the real eigenhand binary of this tree)

namespace {

int run(const std::string& args, std::string* output) {
  const auto r = eigenhand::test::run(args);
  *output = r.output;
  return r.code;
}

}  // namespace

TEST(PoolCommand, BuildsWritesAndRejectsBadInput) {
  test::TempDir dir;
  const std::string design = test::data("designs/gripper2f");
  std::string out;
  // Good input: every grasp of kObjects is form-closed; with transposes.
  const std::string objects = dir.write("objects.yaml", kObjects);
  const std::string pool_file = dir.file("pool.yaml");
  ASSERT_EQ(run("pool build-planar --design " + design + " --objects " + objects + " -o " + pool_file + " --transpose", &out), 0)
      << out;
  EXPECT_NE(out.find("not form-closed (dropped): 0"), std::string::npos) << out;
  const pool::Pool p = pool::load_pool(pool_file, M());
  ASSERT_EQ(p.grasps.size(), 12u);
  EXPECT_EQ(p.grasps[6].id, "cork-01-T");
  // A grasp that is not form-closed is dropped, and kept with --keep-all.
  const std::string slippery = dir.write(
      "slippery.yaml", test::replace_once(kObjects, "defaults: {friction: 0.7,", "defaults: {friction: 0.0,"));
  ASSERT_EQ(run("pool build-planar --design " + design + " --objects " + slippery + " -o " + dir.file("s.yaml"), &out), 0) << out;
  EXPECT_NE(out.find("not form-closed (dropped): "), std::string::npos) << out;
  const std::size_t kept = pool::load_pool(dir.file("s.yaml"), M()).grasps.size();
  EXPECT_GE(kept, 1u);
  EXPECT_LT(kept, 6u);
  ASSERT_EQ(run("pool build-planar --design " + design + " --objects " + slippery + " -o " + dir.file("s.yaml") + " --keep-all",
                &out),
            0)
      << out;
  EXPECT_EQ(pool::load_pool(dir.file("s.yaml"), M()).grasps.size(), 6u);
  // Bad input: FILE:LINE, exit 2, nothing written.
  const std::string bad_text = test::replace_once(kObjects, "shape: ellipse", "shape: torus");
  const std::string bad = dir.write("bad.yaml", bad_text);
  const std::string never = dir.file("never.yaml");
  EXPECT_EQ(run("pool build-planar --design " + design + " --objects " + bad + " -o " + never, &out), 2);
  EXPECT_NE(out.find(bad + ":" + std::to_string(test::line_of(bad_text, "torus")) + ": "), std::string::npos) << out;
  EXPECT_FALSE(std::filesystem::exists(never));
  const std::string clash = dir.write("clash.yaml", test::replace_once(kObjects, "{x: 0, y: 0.1}", "{x: 0, y: 0.005}"));
  EXPECT_EQ(run("pool build-planar --design " + design + " --objects " + clash + " -o " + never, &out), 2);
  EXPECT_NE(out.find(clash + ":9: "), std::string::npos) << out;
  EXPECT_FALSE(std::filesystem::exists(never));
  EXPECT_EQ(run("pool build-planar --design " + design + " -o " + never, &out), 2);  // --objects missing
  EXPECT_EQ(run("pool build-planar --help", &out), 0);
  EXPECT_NE(out.find("--keep-all"), std::string::npos);
  EXPECT_NE(out.find("form-closed"), std::string::npos);
}

