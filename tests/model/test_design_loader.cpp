// The design spec loader: values as written, and every kind of bad input as
// an InputError naming the file and the line.
#include <gtest/gtest.h>

#include <filesystem>

#include "lib/model/link_shapes.hpp"
#include "lib/io/input_error.hpp"
#include "lib/model/design_loader.hpp"
#include "tests/support/fixtures.hpp"
#include "tests/support/temp_files.hpp"

using namespace eigenhand;

TEST(LinearExpr, ParsesAndEvaluates) {
  const std::map<std::string, int> idx{{"w", 0}, {"l_left_1", 1}, {"r", 2}};
  const std::vector<double> v{0.06, 0.005, 0.004};
  model::LinearExpr e;
  std::string why;
  ASSERT_TRUE(model::parse_linear_expr("-0.5*w + l_left_1", idx, &e, &why)) << why;
  EXPECT_DOUBLE_EQ(e.evaluate(v), -0.025);
  ASSERT_TRUE(model::parse_linear_expr("r + 2 * r - 0.001", idx, &e, &why)) << why;
  EXPECT_DOUBLE_EQ(e.evaluate(v), 0.011);
  ASSERT_TRUE(model::parse_linear_expr("1.5e-3", idx, &e, &why));
  EXPECT_DOUBLE_EQ(e.evaluate(v), 0.0015);
  EXPECT_FALSE(model::parse_linear_expr("2*", idx, &e, &why));
  EXPECT_FALSE(model::parse_linear_expr("q + 1", idx, &e, &why));
  EXPECT_NE(why.find("unknown parameter 'q'"), std::string::npos);
  EXPECT_FALSE(model::parse_linear_expr("r r", idx, &e, &why));
  EXPECT_FALSE(model::parse_linear_expr("", idx, &e, &why));
}

TEST(DesignLoader, ShippedGripperValues) {
  const auto& m = test::gripper2f();
  EXPECT_EQ(m.name, "gripper2f");
  EXPECT_DOUBLE_EQ(m.length_scale, 0.05);
  EXPECT_DOUBLE_EQ(m.stable_tolerance, 1e-6);
  EXPECT_DOUBLE_EQ(m.grasp_force, 0.1);
  ASSERT_EQ(m.actuators.size(), 1u);
  ASSERT_EQ(m.tendons.size(), 2u);
  const auto act = model::resolve_actuation(m, m.parameter_values());
  for (int d = 0; d < 6; ++d) {
    EXPECT_DOUBLE_EQ(act.stiffness[d], 0.001);
    EXPECT_DOUBLE_EQ(act.rest[d], 0.0);
    const auto& j = m.joints[m.dof_joints[d]];
    EXPECT_DOUBLE_EQ(j.lower, -1.0);
    EXPECT_DOUBLE_EQ(j.upper, 1.3);
  }
  const auto& l = m.parameters[m.parameter_index.at("l_right_3")];
  EXPECT_TRUE(l.free);
  EXPECT_DOUBLE_EQ(l.value, 0.005);
  EXPECT_DOUBLE_EQ(l.min, -0.005);
  EXPECT_DOUBLE_EQ(l.max, 0.005);
}

namespace {

// Copies the shipped design into a scratch folder with one edit applied and
// returns the InputError that loading it throws.
struct EditedDesign {
  test::TempDir dir;
  std::string yaml, text;
  EditedDesign(const std::string& from, const std::string& to) {
    const std::string src = test::data("designs/gripper2f/");
    std::filesystem::copy_file(src + "gripper2f.urdf", dir.file("gripper2f.urdf"));
    text = test::replace_once(test::read_text(src + "gripper2f.yaml"), from, to);
    yaml = dir.write("gripper2f.yaml", text);
  }
  io::InputError error() const {
    try {
      model::load_design(yaml);
    } catch (const io::InputError& e) {
      return e;
    }
    throw std::runtime_error("expected an InputError");
  }
};

}  // namespace

TEST(DesignLoader, UnknownKeyNamesFileAndLine) {
  EditedDesign d("grasp_force: 0.1", "grasp_forse: 0.1");
  const auto e = d.error();
  EXPECT_EQ(e.file(), d.yaml);
  EXPECT_EQ(e.line(), test::line_of(d.text, "grasp_forse"));
  EXPECT_NE(std::string(e.what()).find("unknown key 'grasp_forse'"), std::string::npos) << e.what();
}

TEST(DesignLoader, DanglingNamesAreErrors) {
  {
    EditedDesign d("  left_2: {stiffness: k_left_2", "  left_9: {stiffness: k_left_2");
    const auto e = d.error();
    EXPECT_EQ(e.line(), test::line_of(d.text, "left_9"));
    EXPECT_NE(std::string(e.what()).find("unknown joint 'left_9'"), std::string::npos) << e.what();
  }
  {
    EditedDesign d("{link: left_2, position: [\"l_left_2\"", "{link: left_7, position: [\"l_left_2\"");
    EXPECT_NE(std::string(d.error().what()).find("unknown link 'left_7'"), std::string::npos);
    EXPECT_EQ(d.error().line(), test::line_of(d.text, "left_7"));
  }
  {
    EditedDesign d("stiffness: k_left_3", "stiffness: k_left_33");
    EXPECT_NE(std::string(d.error().what()).find("unknown parameter 'k_left_33'"), std::string::npos);
  }
  {
    EditedDesign d("actuator: flexor", "actuator: extensor");
    EXPECT_NE(std::string(d.error().what()).find("unknown actuator 'extensor'"), std::string::npos);
  }
}

TEST(DesignLoader, BadValuesAreErrors) {
  {
    EditedDesign d("l_left_1: {value: 0.005, free: true, min: -0.005, max: 0.005}",
                   "l_left_1: {value: 0.005, free: true, min: 0.005, max: -0.005}");
    EXPECT_NE(std::string(d.error().what()).find("is above max"), std::string::npos) << d.error().what();
    EXPECT_EQ(d.error().line(), test::line_of(d.text, "l_left_1: {"));
  }
  {
    EditedDesign d("length_scale: 0.05", "length_scale: fifty");
    EXPECT_NE(std::string(d.error().what()).find("expected a number"), std::string::npos);
  }
  {
    EditedDesign d("urdf: gripper2f.urdf", "urdf: missing.urdf");
    EXPECT_NE(std::string(d.error().what()).find("missing.urdf: cannot open file"), std::string::npos) << d.error().what();
  }
  {
    EditedDesign d("format: eigenhand-design/1", "format: eigenhand-design/9");
    EXPECT_NE(std::string(d.error().what()).find("unsupported format"), std::string::npos);
  }
}

// links: NAME: {length: EXPR} stretches a link along its child joint's
// origin: here gripper2f's left_1 (child joint left_2 at (0, 0.040, 0)) to
// 0.05 m, s = 1.25 along y.
TEST(DesignLoader, LinkLengthStretchesTheLinkItsChildJointAndItsRoutingPoints) {
  EditedDesign d("\nsprings:", "\nlinks:\n  left_1: {length: \"d + 0.018\"}\nsprings:");
  const model::HandModel base = model::load_design(test::data("designs/gripper2f"));
  const model::HandModel m = model::load_design(d.yaml);
  const int l = m.link_index("left_1"), j = m.joint_index("left_2");
  ASSERT_GE(l, 0);
  EXPECT_NEAR(m.links[static_cast<std::size_t>(l)].stretch, 1.25, 1e-15);
  EXPECT_TRUE(m.links[static_cast<std::size_t>(l)].stretch_axis.isApprox(Eigen::Vector3d::UnitY(), 1e-15));
  EXPECT_TRUE(m.joints[static_cast<std::size_t>(j)].origin.translation().isApprox(Eigen::Vector3d(0, 0.05, 0), 1e-15));
  for (std::size_t k = 0; k < m.joints.size(); ++k)  // the other joints stay
    if (static_cast<int>(k) != j) EXPECT_TRUE(m.joints[k].origin.isApprox(base.joints[k].origin, 0.0));
  // Routing points on left_1: (l_left_1, r, 0) -> (l_left_1, 1.25 r, 0) and
  // (l_left_2, r + d, 0) -> (l_left_2, 1.25 (r + d), 0), for any values of
  // the free l_left_* (the expressions stay linear in them).
  const model::Tendon& t = m.tendons[0];
  const model::Tendon& t0 = base.tendons[0];
  std::vector<double> v = m.parameter_values();
  for (double shift : {0.0, 0.003}) {
    v[static_cast<std::size_t>(m.parameter_index.at("l_left_1"))] = shift;
    v[static_cast<std::size_t>(m.parameter_index.at("l_left_2"))] = -shift;
    for (std::size_t k = 0; k < t.points.size(); ++k) {
      const model::RoutingPoint &p = t.points[k], &p0 = t0.points[k];
      const double s = p.link == l ? 1.25 : 1.0;
      EXPECT_NEAR(p.x.evaluate(v), p0.x.evaluate(v), 1e-15) << k;
      EXPECT_NEAR(p.y.evaluate(v), s * p0.y.evaluate(v), 1e-15) << k;
      EXPECT_NEAR(p.z.evaluate(v), p0.z.evaluate(v), 1e-15) << k;
    }
  }
  // The collision mesh of left_1 stretches along y only; the others stay.
  const auto meshes0 = model::load_link_meshes(base), meshes = model::load_link_meshes(m);
  const auto& a = meshes0[static_cast<std::size_t>(l)].vertices;
  const auto& b = meshes[static_cast<std::size_t>(l)].vertices;
  ASSERT_EQ(a.rows(), b.rows());
  ASSERT_GT(a.rows(), 0);
  EXPECT_NEAR(b.col(1).maxCoeff(), 1.25 * a.col(1).maxCoeff(), 1e-15);
  EXPECT_NEAR(b.col(1).minCoeff(), 1.25 * a.col(1).minCoeff(), 1e-15);
  EXPECT_EQ(b.col(0), a.col(0));
  EXPECT_EQ(b.col(2), a.col(2));
  for (std::size_t k = 0; k < meshes.size(); ++k)
    if (static_cast<int>(k) != l) EXPECT_EQ(meshes[k].vertices, meshes0[k].vertices) << k;
  // The URDF's own length gives the URDF's model exactly.
  EditedDesign same("\nsprings:", "\nlinks:\n  left_1: {length: 0.040}\nsprings:");
  const model::HandModel n = model::load_design(same.yaml);
  EXPECT_EQ(n.links[static_cast<std::size_t>(l)].stretch, 1.0);
  EXPECT_EQ(n.joints[static_cast<std::size_t>(j)].origin.translation(), base.joints[static_cast<std::size_t>(j)].origin.translation());
}

TEST(DesignLoader, BadLinkLengthsAreErrors) {
  auto message_and_line = [](const std::string& links, const std::string& needle, const std::string& line_of) {
    EditedDesign d("\nsprings:", "\nlinks:\n" + links + "springs:");
    const auto e = d.error();
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    EXPECT_EQ(e.line(), test::line_of(d.text, line_of)) << e.what();
  };
  message_and_line("  left_9: {length: 0.05}\n", "unknown link 'left_9'", "left_9");
  message_and_line("  left_3: {length: 0.05}\n", "link 'left_3' has 0 child joints", "left_3: {length");
  message_and_line("  palm: {length: 0.05}\n", "link 'palm' has 2 child joints", "palm: {length");
  message_and_line("  left_1: {length: -0.01}\n", "length must be positive", "left_1: {length");
  message_and_line("  left_1: {length: l_left_1}\n", "parameter 'l_left_1' is free", "left_1: {length");
  message_and_line("  left_1: {lenght: 0.05}\n", "unknown key 'lenght'", "left_1: {lenght");
}

// An actuator force is a number or an expression of fixed parameters,
// evaluated at load (an override reloads it); a free parameter is refused.
TEST(DesignLoader, ActuatorForceTakesFixedParameters) {
  EditedDesign d("flexor: {force: 1.0}", "flexor: {force: \"250*r\"}");
  EXPECT_DOUBLE_EQ(model::load_design(d.yaml).actuators.at(0).force, 1.0);
  EXPECT_DOUBLE_EQ(model::load_design(d.yaml, {{"r", 0.01}}).actuators.at(0).force, 2.5);
  EditedDesign f("flexor: {force: 1.0}", "flexor: {force: l_left_1}");
  const auto e = f.error();
  EXPECT_NE(std::string(e.what()).find("parameter 'l_left_1' is free"), std::string::npos) << e.what();
  EXPECT_EQ(e.line(), test::line_of(f.text, "flexor: {force: l_left_1}")) << e.what();
  EditedDesign n("flexor: {force: 1.0}", "flexor: {force: \"-r\"}");
  EXPECT_NE(std::string(n.error().what()).find("negative actuator force"), std::string::npos);
}
