// Degenerate and invalid soft-finger inputs (a status and a message, never a
// silent NaN), and the pool's `soft_model` key: torsion derived at load time,
// bad values reported as FILE:LINE.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "lib/contact/soft_finger.hpp"
#include "lib/io/input_error.hpp"
#include "lib/pool/pool.hpp"
#include "tests/support/one_contact_pool.hpp"
#include "tests/support/fixtures.hpp"
#include "tests/support/temp_files.hpp"

using namespace eigenhand;
using contact::SoftFingerStatus;

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

contact::SoftFingerInput base(contact::SoftModel m = contact::SoftModel::winkler) {
  contact::SoftFingerInput in;
  in.model = m;
  in.load = 0.1;
  in.friction = 0.8;
  in.finger_radii = {0.01, kInfinity};
  in.object_radii = {0.02, 0.02};
  in.depth = 0.002;
  in.modulus = 1e6;
  in.finger_modulus = 2e6;
  in.finger_poisson = 0.49;
  in.object_modulus = kInfinity;
  in.object_poisson = 0.3;
  return in;
}

void expect_status(const contact::SoftFingerInput& in, SoftFingerStatus s, const std::string& needle) {
  const contact::SoftFingerResult r = contact::soft_finger_model(in);
  EXPECT_EQ(r.status, s) << contact::to_string(r.status) << ": " << r.message;
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.message.find(needle), std::string::npos) << r.message;
  EXPECT_TRUE(std::isnan(r.torsion) && std::isnan(r.a) && std::isnan(r.b));
}

}  // namespace

TEST(SoftFingerStatus, DegenerateGeometryIsNamed) {
  auto in = base();
  in.finger_radii = {kInfinity, kInfinity};
  in.object_radii = {kInfinity, kInfinity};
  expect_status(in, SoftFingerStatus::flat_contact, "both surfaces are flat");
  const auto flat = contact::soft_finger_model(in);
  EXPECT_TRUE(std::isinf(flat.r_major) && std::isinf(flat.r_minor));
  in.finger_radii = {0.01, 0.01};
  in.object_radii = {-0.01, -0.01};  // a ball in a socket of its own radius
  expect_status(in, SoftFingerStatus::flat_contact, "fit each other exactly");
  in.object_radii = {kInfinity, kInfinity};
  in.finger_radii = {0.01, kInfinity};  // cylinder on a plane
  expect_status(in, SoftFingerStatus::line_contact, "line contact");
  in.finger_radii = {0.02, 0.02};
  in.object_radii = {-0.01, -0.01};  // a ball in a tighter socket
  expect_status(in, SoftFingerStatus::interpenetrating, "intersect");
  for (const auto m : {contact::SoftModel::winkler, contact::SoftModel::hertz}) {
    in = base(m);
    in.finger_radii = {kInfinity, kInfinity};
    in.object_radii = {kInfinity, kInfinity};
    expect_status(in, SoftFingerStatus::flat_contact, "flat");
  }
}

TEST(SoftFingerStatus, InvalidValuesAreRefused) {
  const std::pair<void (*)(contact::SoftFingerInput&), const char*> cases[] = {
      {[](contact::SoftFingerInput& i) { i.load = 0; }, "load"},
      {[](contact::SoftFingerInput& i) { i.load = -1; }, "load"},
      {[](contact::SoftFingerInput& i) { i.load = std::nan(""); }, "load"},
      {[](contact::SoftFingerInput& i) { i.friction = -0.1; }, "friction"},
      {[](contact::SoftFingerInput& i) { i.finger_radii[0] = 0; }, "finger radius"},
      {[](contact::SoftFingerInput& i) { i.object_radii[1] = std::nan(""); }, "object radius"},
      {[](contact::SoftFingerInput& i) { i.depth = 0; }, "depth"},
      {[](contact::SoftFingerInput& i) { i.modulus = -1e6; }, "modulus"},
      {[](contact::SoftFingerInput& i) { i.modulus = kInfinity; }, "modulus"},
  };
  for (const auto& [edit, needle] : cases) {
    auto in = base();
    edit(in);
    expect_status(in, SoftFingerStatus::invalid_input, needle);
  }
  const std::pair<void (*)(contact::SoftFingerInput&), const char*> hertz_cases[] = {
      {[](contact::SoftFingerInput& i) { i.finger_modulus = 0; }, "finger_modulus"},
      {[](contact::SoftFingerInput& i) { i.finger_modulus = kInfinity; }, "both be rigid"},
      {[](contact::SoftFingerInput& i) { i.finger_poisson = 0.6; }, "finger_poisson"},
      {[](contact::SoftFingerInput& i) { i.object_poisson = -1; }, "object_poisson"},
  };
  for (const auto& [edit, needle] : hertz_cases) {
    auto in = base(contact::SoftModel::hertz);
    edit(in);
    expect_status(in, SoftFingerStatus::invalid_input, needle);
  }
}

TEST(SoftFingerStatus, OutsideTheModelsDomain) {
  auto in = base();
  in.load = 1e4;  // compresses the 2 mm layer by more than 2 mm
  expect_status(in, SoftFingerStatus::out_of_range, "depth");
  in = base(contact::SoftModel::hertz);
  in.finger_radii = {0.01, 1e5};
  in.object_radii = {kInfinity, kInfinity};
  expect_status(in, SoftFingerStatus::out_of_range, "line contact");
  // Zero friction is allowed: no frictional torque.
  in = base();
  in.friction = 0;
  EXPECT_EQ(contact::soft_finger_model(in).torsion, 0.0);
}

// ---- Pool integration ----

namespace {

std::string pool_text(const std::string& contact_tail) { return test::one_contact_pool(contact_tail); }

const std::string kWinkler =
    "        model: soft\n"
    "        soft_model: {model: winkler, load: 0.1, finger_radii: [0.01, .inf], object_radii: [0.02, 0.02], angle: 0.0,\n"
    "                     depth: 0.002, modulus: 1.0e6}\n";

class SoftPool : public ::testing::Test {
 protected:
  test::TempDir dir;
  pool::Pool load(const std::string& text) { return pool::load_pool(dir.write("pool.yaml", text), test::gripper2f()); }
  void expect_rejected(const std::string& text, const std::string& line_needle, const std::string& needle) {
    const std::string path = dir.write("bad.yaml", text);
    try {
      pool::load_pool(path, test::gripper2f());
      ADD_FAILURE() << "accepted:\n" << text;
    } catch (const io::InputError& e) {
      EXPECT_EQ(e.file(), path);
      EXPECT_EQ(e.line(), test::line_of(text, line_needle)) << e.what();
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  }
};

}  // namespace

TEST_F(SoftPool, WinklerSoftModelLoadsWithTheDerivedTorsion) {
  const pool::Pool p = load(pool_text(kWinkler));
  const pool::Contact& c = p.grasps.at(0).contacts.at(0);
  // Appendix C by hand: R' = 0.02, R'' = 0.02/3 (finger cylinder on a sphere), then eq. 7.7.
  const double delta = std::sqrt(0.1 * 0.002 / (1.0e6 * std::numbers::pi * std::sqrt(0.02 * 0.02 / 3)));
  const double a = std::sqrt(2 * delta * 0.02), b = std::sqrt(2 * delta * 0.02 / 3);
  EXPECT_NEAR(c.torsion, 8.0 / 15.0 * 0.8 * std::sqrt(a * b), 1e-15);
  EXPECT_NEAR(c.torsion, 5.587158e-4, 1e-9);
  ASSERT_TRUE(c.soft_model.has_value());
  EXPECT_EQ(c.soft_model->model, contact::SoftModel::winkler);
  EXPECT_EQ(c.soft_model->friction, 0.8);
  // The plain `torsion` contact is unchanged.
  EXPECT_EQ(p.grasps[0].contacts.at(1).torsion, 0.002);
  EXPECT_FALSE(p.grasps[0].contacts[1].soft_model.has_value());
}

TEST_F(SoftPool, HertzSoftModelAndTheExactFormula) {
  const std::string hertz =
      "        model: soft\n"
      "        soft_model:\n"
      "          model: hertz\n"
      "          formula: exact\n"
      "          load: 0.05\n"
      "          finger_radii: [0.01, 0.01]\n"
      "          object_radii: [.inf, .inf]\n"
      "          finger_modulus: 2.0e6\n"
      "          finger_poisson: 0.5\n"
      "          object_modulus: .inf\n"
      "          object_poisson: 0.3\n";
  const pool::Contact c = load(pool_text(hertz)).grasps[0].contacts[0];
  const double a = std::cbrt(3 * 0.05 * 0.01 / (4 * 2.0e6 / 0.75));  // sphere on a rigid plane
  EXPECT_NEAR(c.torsion, 3 * std::numbers::pi / 16 * 0.8 * a, 1e-15);
}

TEST_F(SoftPool, BadSoftModelsAreReportedWithTheirLine) {
  const std::string t = pool_text(kWinkler);
  expect_rejected(test::replace_once(t, "model: soft\n", "model: soft\n        torsion: 0.002\n"), "soft_model:", "not both");
  expect_rejected(test::replace_once(t, "model: soft\n", "model: pcwf\n"), "soft_model:", "soft contacts only");
  expect_rejected(test::replace_once(t, "[0.01, .inf], object_radii: [0.02, 0.02]", "[.inf, .inf], object_radii: [.inf, .inf]"),
                  "soft_model:", "both surfaces are flat");
  expect_rejected(test::replace_once(t, "object_radii: [0.02, 0.02]", "object_radii: [.inf, .inf]"), "soft_model:", "line contact");
  expect_rejected(test::replace_once(t, "load: 0.1", "load: -0.1"), "soft_model:", "load");
  expect_rejected(test::replace_once(t, "[0.01, .inf]", "[0.01]"), "soft_model:", "2 principal radii");
  expect_rejected(test::replace_once(t, "[0.01, .inf]", "[0, .inf]"), "soft_model:", "cannot be 0");
  expect_rejected(test::replace_once(t, "model: winkler", "model: rubber"), "soft_model:", "winkler or hertz");
  expect_rejected(test::replace_once(t, "angle: 0.0", "angel: 0.0"), "soft_model:", "unknown key 'angel'");
  expect_rejected(test::replace_once(t, "modulus: 1.0e6}", "modulus: 1.0e6, finger_poisson: 0.5}"), "depth:", "hertz model");
  expect_rejected(test::replace_once(t, ", modulus: 1.0e6}", "}"), "soft_model:", "missing required key 'modulus'");
  expect_rejected(test::replace_once(t, "modulus: 1.0e6", "modulus: 10.0"), "soft_model:", "compressed");
  // On a line of its own, a bad value is reported at its own line.
  const std::string block = test::replace_once(
      t, "soft_model: {model: winkler, load: 0.1, finger_radii: [0.01, .inf], object_radii: [0.02, 0.02], angle: 0.0,\n"
         "                     depth: 0.002, modulus: 1.0e6}",
      "soft_model:\n          model: winkler\n          load: 0.1\n          finger_radii: [0.01, .inf]\n"
      "          object_radii: [0.02, 0.02]\n          depth: -0.002\n          modulus: 1.0e6");
  expect_rejected(block, "depth: -0.002", "depth");
}
