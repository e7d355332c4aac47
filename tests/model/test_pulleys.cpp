// Constant-moment-arm tendon elements (pulleys, thesis §6.4.1 and App. B) and
// parameter products with at most one free factor, with load-time overrides.
// Designs are built in a scratch folder from the shipped gripper2f files.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "lib/blocks/linear_actuation.hpp"
#include "lib/io/input_error.hpp"
#include "lib/model/design_loader.hpp"
#include "lib/model/kinematics.hpp"
#include "lib/model/tendon.hpp"
#include "tests/support/fixtures.hpp"
#include "tests/support/temp_files.hpp"

using namespace eigenhand;

namespace {

// gripper2f with three extra parameters and pulley tendons: the left tendon
// keeps its routing points and adds pulleys on left_1 and left_3; the right
// tendon is pulleys only.
const char* kExtraParameters =
    "parameters:\n"
    "  a_prox: {value: 0.006, free: true, min: 0.001, max: 0.01}\n"
    "  tr: {value: 0.6, min: 0.2, max: 1.0}\n"
    "  sr: {value: 0.3, min: 0.1, max: 1.0}\n";

const char* kTendons =
    "tendons:\n"
    "  left_flexor:\n"
    "    actuator: flexor\n"
    "    ratio: 1.0\n"
    "    points:\n"
    "      - {link: palm,      position: [\"-0.5*w + l_left_1\", \"-r\", 0]}\n"
    "      - {link: left_1, position: [\"l_left_1\", \"r\", 0]}\n"
    "      - {link: left_1, position: [\"l_left_2\", \"r + d\", 0]}\n"
    "      - {link: left_2, position: [\"l_left_2\", \"r\", 0]}\n"
    "    pulleys:\n"
    "      - {joint: left_1, radius: a_prox}\n"
    "      - {joint: left_3, radius: \"a_prox*tr\"}\n"
    "  right_flexor:\n"
    "    actuator: flexor\n"
    "    ratio: 0.5\n"
    "    pulleys:\n"
    "      - {joint: right_1, radius: \"0.5*a_prox*tr\"}\n"
    "      - {joint: right_2, radius: \"2*r*sr + 0.001\"}\n";

struct PulleyDesign {
  test::TempDir dir;
  std::string yaml, text;
  explicit PulleyDesign(const std::string& from = "", const std::string& to = "", bool add_fixed_joint = false) {
    const std::string src = test::data("designs/gripper2f/");
    std::string urdf = test::read_text(src + "gripper2f.urdf");
    if (add_fixed_joint)
      urdf = test::replace_once(urdf, "</robot>",
                                "  <link name=\"left_tip\"/>\n"
                                "  <joint name=\"left_tip\" type=\"fixed\">\n"
                                "    <parent link=\"left_3\"/><child link=\"left_tip\"/>\n"
                                "    <origin xyz=\"0 0.036 0\" rpy=\"0 0 0\"/>\n"
                                "  </joint>\n</robot>");
    dir.write("gripper2f.urdf", urdf);
    std::string y = test::read_text(src + "gripper2f.yaml");
    y = test::replace_once(y, "parameters:\n", kExtraParameters);
    y = y.substr(0, y.find("tendons:\n")) + kTendons;
    // These tendons leave the gripper's offsets l_left_3, l_right_* unused: a
    // free parameter nothing uses is refused, so they are fixed here.
    for (const std::string p : {"l_left_3", "l_right_1", "l_right_2", "l_right_3"})
      y = test::replace_once(y, p + ": {value: 0.005, free: true", p + ": {value: 0.005, free: false");
    if (!from.empty()) y = test::replace_once(y, from, to);
    text = y;
    yaml = dir.write("gripper2f.yaml", y);
  }
  model::HandModel load(const std::map<std::string, double>& overrides = {}) const {
    return model::load_design(yaml, overrides);
  }
  io::InputError error(const std::map<std::string, double>& overrides = {}) const {
    try {
      load(overrides);
    } catch (const io::InputError& e) {
      return e;
    }
    throw std::runtime_error("expected an InputError");
  }
};

Eigen::VectorXd random_posture(int n, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-0.9, 1.25);
  Eigen::VectorXd q(n);
  for (int i = 0; i < n; ++i) q[i] = u(rng);
  return q;
}

}  // namespace

TEST(LinearExprProducts, FixedFactorsFoldIntoTheCoefficient) {
  const std::map<std::string, int> idx{{"a", 0}, {"tr", 1}, {"k", 2}};
  const std::vector<double> v{0.006, 0.6, 0.05};
  const std::vector<bool> free{true, false, false};
  model::LinearExpr e;
  std::string why;
  ASSERT_TRUE(model::parse_linear_expr("0.5*a_x", {{"a_x", 0}}, v, free, &e, &why)) << why;
  ASSERT_TRUE(model::parse_linear_expr("0.5*a*tr", idx, v, free, &e, &why)) << why;
  ASSERT_EQ(e.terms.size(), 1u);
  EXPECT_EQ(e.terms[0].first, 0);
  EXPECT_DOUBLE_EQ(e.terms[0].second, 0.3);
  EXPECT_EQ(e.folded, std::vector<int>{1});
  EXPECT_DOUBLE_EQ(e.evaluate(v), 0.5 * 0.006 * 0.6);
  // Still linear in the free one: a new value of a changes the result, tr's
  // value was taken at parse time.
  EXPECT_DOUBLE_EQ(e.evaluate({0.01, 0.9, 0.05}), 0.5 * 0.01 * 0.6);
  ASSERT_TRUE(model::parse_linear_expr("a * tr * 2 - k*tr + 0.001 + tr", idx, v, free, &e, &why)) << why;
  EXPECT_DOUBLE_EQ(e.evaluate(v), 0.006 * 0.6 * 2 - 0.05 * 0.6 + 0.001 + 0.6);
  EXPECT_EQ(e.terms.size(), 2u);  // 1.2 a, and the lone fixed name tr stays a term
  EXPECT_NEAR(e.constant, -0.03 + 0.001, 1e-15);
  ASSERT_TRUE(model::parse_linear_expr("2*3*k", idx, v, free, &e, &why)) << why;
  EXPECT_DOUBLE_EQ(e.evaluate(v), 0.3);
  // Two free factors: refused, naming both.
  const std::vector<bool> both{true, true, false};
  EXPECT_FALSE(model::parse_linear_expr("0.5*a*tr", idx, v, both, &e, &why));
  EXPECT_NE(why.find("product of two free parameters 'a' and 'tr'"), std::string::npos) << why;
  // Without values every name counts as free.
  EXPECT_FALSE(model::parse_linear_expr("a*k", idx, &e, &why));
  EXPECT_NE(why.find("'a' and 'k'"), std::string::npos) << why;
  EXPECT_FALSE(model::parse_linear_expr("a*", idx, v, free, &e, &why));
  EXPECT_FALSE(model::parse_linear_expr("a*b", idx, v, free, &e, &why));
  EXPECT_NE(why.find("unknown parameter 'b'"), std::string::npos) << why;
}

TEST(Pulleys, JacobianIsMinusLengthGradient) {
  PulleyDesign d;
  const auto m = d.load();
  ASSERT_EQ(m.tendons.size(), 2u);
  EXPECT_EQ(m.tendons[0].points.size(), 4u);
  EXPECT_EQ(m.tendons[0].pulleys.size(), 2u);
  EXPECT_TRUE(m.tendons[1].points.empty());
  std::mt19937 rng(3);
  const double h = 1e-6;
  const auto act = model::resolve_actuation(m, m.parameter_values());
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::VectorXd q = random_posture(m.dofs(), rng);
    std::vector<Eigen::Isometry3d> poses;
    model::forward_kinematics(m, q, poses);
    Eigen::MatrixXd Jd;
    ASSERT_TRUE(model::tendon_jacobian(m, act, poses, Jd));
    for (int k = 0; k < m.dofs(); ++k) {
      Eigen::VectorXd qp = q, qm = q;
      qp[k] += h;
      qm[k] -= h;
      std::vector<Eigen::Isometry3d> pp, pm;
      model::forward_kinematics(m, qp, pp);
      model::forward_kinematics(m, qm, pm);
      const Eigen::VectorXd Lp = model::tendon_lengths(act, pp, qp), Lm = model::tendon_lengths(act, pm, qm);
      // J_d = -sum_t ratio_t dL_t/dq
      const double dL = (1.0 * (Lp[0] - Lm[0]) + 0.5 * (Lp[1] - Lm[1])) / (2 * h);
      EXPECT_NEAR(Jd(0, k), -dL, 1e-7) << "trial " << trial << " dof " << k;
    }
  }
}

TEST(Pulleys, TorquesAreTheRadiiPlusTheRoutingPoints) {
  PulleyDesign d;
  const auto m = d.load();
  const auto pv = m.parameter_values();
  const double a = 0.006, tr = 0.6, sr = 0.3, r = 0.004, l = 0.005;
  std::mt19937 rng(9);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::VectorXd q = random_posture(m.dofs(), rng);
    std::vector<Eigen::Isometry3d> poses;
    model::forward_kinematics(m, q, poses);
    Eigen::MatrixXd Jd;
    ASSERT_TRUE(model::tendon_jacobian(m, model::resolve_actuation(m, pv), poses, Jd));
    const auto dof = [&](const char* j) { return m.joints[static_cast<std::size_t>(m.joint_index(j))].dof; };
    // Left: the routing points span joints left_1 and left_2 (closed form of
    // conventions.md), pulleys add a on left_1 and a*tr on left_3.
    auto route = [&](double qi) { return l * std::cos(qi / 2) + r * std::sin(qi / 2); };
    EXPECT_NEAR(Jd(0, dof("left_1")), route(q[dof("left_1")]) + a, 1e-12);
    EXPECT_NEAR(Jd(0, dof("left_2")), route(q[dof("left_2")]), 1e-12);
    EXPECT_NEAR(Jd(0, dof("left_3")), a * tr, 1e-15);
    // Right: pulleys only, at ratio 0.5, whatever the posture.
    EXPECT_NEAR(Jd(0, dof("right_1")), 0.5 * 0.5 * a * tr, 1e-15);
    EXPECT_NEAR(Jd(0, dof("right_2")), 0.5 * (2 * r * sr + 0.001), 1e-15);
    EXPECT_EQ(Jd(0, dof("right_3")), 0.0);
  }
}

TEST(Pulleys, LinearInTheFreeRadius) {
  PulleyDesign d;
  const auto m = d.load();
  const int a = m.parameter_index.at("a_prox");
  Eigen::VectorXd q = Eigen::VectorXd::Constant(m.dofs(), 0.3);
  const auto lin = blocks::linear_actuation(m, m.parameter_values(), {a}, Eigen::VectorXd::Constant(1, 0.001),
                                            Eigen::VectorXd::Constant(1, 0.01), q, 1.0);
  const auto dof = [&](const char* j) { return m.joints[static_cast<std::size_t>(m.joint_index(j))].dof; };
  EXPECT_NEAR(lin.B(dof("left_1"), 0), 1.0, 1e-9);
  EXPECT_NEAR(lin.B(dof("left_3"), 0), 0.6, 1e-9);
  EXPECT_NEAR(lin.B(dof("right_1"), 0), 0.5 * 0.5 * 0.6, 1e-9);
  EXPECT_NEAR(lin.B(dof("left_2"), 0), 0.0, 1e-9);
  // tr was folded into a's coefficient: it can neither be freed nor moved.
  EXPECT_TRUE(m.parameters[static_cast<std::size_t>(m.parameter_index.at("tr"))].folded);
  EXPECT_FALSE(m.parameters[static_cast<std::size_t>(a)].folded);
  const int tr = m.parameter_index.at("tr");
  EXPECT_THROW(blocks::linear_actuation(m, m.parameter_values(), {tr}, Eigen::VectorXd::Constant(1, 0.2),
                                        Eigen::VectorXd::Constant(1, 1.0), q, 1.0),
               std::invalid_argument);
  auto v = m.parameter_values();
  v[static_cast<std::size_t>(tr)] = 0.8;
  EXPECT_THROW(blocks::linear_actuation(m, v, {a}, Eigen::VectorXd::Constant(1, 0.001),
                                        Eigen::VectorXd::Constant(1, 0.01), q, 1.0),
               std::invalid_argument);
}

TEST(Pulleys, OverridesChangeTheFoldedValues) {
  PulleyDesign d;
  const auto m = d.load({{"tr", 0.8}, {"sr", 0.5}, {"a_prox", 0.008}});
  const auto act = model::resolve_actuation(m, m.parameter_values());
  EXPECT_DOUBLE_EQ(m.parameters[static_cast<std::size_t>(m.parameter_index.at("tr"))].value, 0.8);
  ASSERT_EQ(act.routes[1].pulleys.size(), 2u);
  EXPECT_NEAR(act.routes[1].pulleys[0].radius, 0.5 * 0.008 * 0.8, 1e-15);
  EXPECT_NEAR(act.routes[1].pulleys[1].radius, 2 * 0.004 * 0.5 + 0.001, 1e-15);
  EXPECT_NEAR(act.routes[0].pulleys[1].radius, 0.008 * 0.8, 1e-15);
  // Overriding a fixed parameter to a value inside its bounds, or a free one.
  EXPECT_NO_THROW(d.load({{"tr", 0.2}}));
  EXPECT_NO_THROW(d.load({{"l_left_1", -0.005}}));
}

TEST(Pulleys, BadOverridesAreErrors) {
  PulleyDesign d;
  {
    const auto e = d.error({{"torque_ratio", 0.5}});
    EXPECT_EQ(e.file(), d.yaml);
    EXPECT_NE(std::string(e.what()).find("override of unknown parameter 'torque_ratio'"), std::string::npos)
        << e.what();
  }
  {
    const auto e = d.error({{"a_prox", 0.02}});
    EXPECT_EQ(e.line(), test::line_of(d.text, "a_prox: {"));
    EXPECT_NE(std::string(e.what()).find("outside"), std::string::npos) << e.what();
  }
  {
    const auto e = d.error({{"tr", 0.1}});
    EXPECT_EQ(e.line(), test::line_of(d.text, "tr: {"));
  }
}

TEST(Pulleys, BadInputNamesFileAndLine) {
  {
    PulleyDesign d("{joint: left_3, radius", "{joint: left_9, radius");
    const auto e = d.error();
    EXPECT_EQ(e.file(), d.yaml);
    EXPECT_EQ(e.line(), test::line_of(d.text, "left_9"));
    EXPECT_NE(std::string(e.what()).find("unknown joint 'left_9'"), std::string::npos) << e.what();
  }
  {
    PulleyDesign d("{joint: left_3, radius", "{joint: left_tip, radius", true);
    const auto e = d.error();
    EXPECT_EQ(e.line(), test::line_of(d.text, "left_tip"));
    EXPECT_NE(std::string(e.what()).find("joint 'left_tip' is not revolute"), std::string::npos) << e.what();
  }
  {
    PulleyDesign d("{joint: left_3, radius: \"a_prox*tr\"}", "{joint: left_3}");
    const auto e = d.error();
    EXPECT_EQ(e.line(), test::line_of(d.text, "{joint: left_3}"));
    EXPECT_NE(std::string(e.what()).find("missing required key 'radius'"), std::string::npos) << e.what();
  }
  {
    PulleyDesign d("{joint: left_3, radius: \"a_prox*tr\"}", "{joint: left_3, radius: \"a_prox*l_left_1\"}");
    const auto e = d.error();
    EXPECT_EQ(e.line(), test::line_of(d.text, "a_prox*l_left_1"));
    EXPECT_NE(std::string(e.what()).find("product of two free parameters 'a_prox' and 'l_left_1'"), std::string::npos)
        << e.what();
  }
  {
    PulleyDesign d("{joint: right_1, radius: \"0.5*a_prox*tr\"}", "{joint: right_1, radius: \"0.5*a_prox*trr\"}");
    EXPECT_NE(std::string(d.error().what()).find("unknown parameter 'trr'"), std::string::npos);
  }
  {
    PulleyDesign d("    pulleys:\n      - {joint: right_1", "    pulleys: []\n    xpulleys:\n      - {joint: right_1");
    EXPECT_NE(std::string(d.error().what()).find("unknown key 'xpulleys'"), std::string::npos) << d.error().what();
  }
  {
    // Neither pulleys nor 2 points.
    PulleyDesign d("    ratio: 0.5\n    pulleys:\n      - {joint: right_1, radius: \"0.5*a_prox*tr\"}\n"
                   "      - {joint: right_2, radius: \"2*r*sr + 0.001\"}\n",
                   "    ratio: 0.5\n    pulleys: []\n");
    const auto e = d.error();
    EXPECT_NE(std::string(e.what()).find("needs at least one pulley or 2 routing points"), std::string::npos)
        << e.what();
  }
}
