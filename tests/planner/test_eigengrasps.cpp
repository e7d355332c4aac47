// Eigengrasp subspaces (thesis (4.2)): projection onto the subspace and back,
// clamping to the joint limits, and the file format's checks (FILE:LINE).
#include <gtest/gtest.h>

#include <Eigen/QR>

#include "lib/io/input_error.hpp"
#include "lib/planner/eigengrasps.hpp"
#include "tests/support/fixtures.hpp"
#include "tests/support/temp_files.hpp"

using namespace eigenhand;

namespace {

// A subspace of gripper2f with non-orthogonal, non-unit eigengrasps.
const char* kFile = R"(format: eigenhand-eigengrasps/1
design: gripper2f
origin: {left_1: 0.1, left_2: 0.2, left_3: 0.05, right_1: 0.1, right_2: 0.2, right_3: 0.05}
eigengrasps:
  - name: close
    joints: {left_1: 1, left_2: 0.5, right_1: 1, right_2: 0.5}
    min: -0.5
    max: 0.8
  - name: curl
    joints: {left_2: -0.3, left_3: 1, right_2: -0.3, right_3: 1.2}
    min: -0.4
    max: 0.4
desired_contacts:
  - {link: left_3, position: [0.006, 0.02, 0], normal: [1, 0, 0]}
)";

planner::EigengraspFile load_text(const std::string& text) {
  test::TempDir dir;
  return planner::load_eigengrasps(dir.write("eigengrasps.yaml", text), test::gripper2f());
}

// The InputError that loading `text` throws (fails the test if none).
io::InputError error_of(const std::string& text) {
  try {
    load_text(text);
  } catch (const io::InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError for:\n" << text;
  return io::InputError("", 0, "");
}

}  // namespace

TEST(Eigengrasps, LoadsTheFile) {
  const auto f = load_text(kFile);
  const auto& s = f.space;
  ASSERT_EQ(s.dofs(), 6);
  ASSERT_EQ(s.size(), 2);
  EXPECT_EQ(s.names()[1], "curl");
  EXPECT_DOUBLE_EQ(s.origin()[1], 0.2);
  EXPECT_DOUBLE_EQ(s.basis()(5, 1), 1.2);  // right_3 is dof 5 (depth first, by name)
  EXPECT_DOUBLE_EQ(s.basis()(2, 0), 0.0);  // left_3 not named in `close`
  EXPECT_DOUBLE_EQ(s.amplitude_min()[0], -0.5);
  EXPECT_DOUBLE_EQ(s.amplitude_max()[1], 0.4);
  ASSERT_EQ(f.desired_contacts.size(), 1u);
  EXPECT_EQ(f.desired_contacts[0].link, test::gripper2f().link_index("left_3"));
  EXPECT_EQ(f.desired_contacts[0].line, 14);
}

TEST(Eigengrasps, PostureInTheSpanProjectsOntoItself) {
  const auto s = load_text(kFile).space;
  for (const auto& a : {Eigen::Vector2d(0.3, -0.2), Eigen::Vector2d(-0.45, 0.39), Eigen::Vector2d(0, 0)}) {
    const Eigen::VectorXd q = s.posture(a);
    ASSERT_TRUE(s.within_joint_limits(q));
    EXPECT_LE((s.amplitudes(q) - a).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LE((s.project(q) - q).cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST(Eigengrasps, OrthogonalPartIsRemoved) {
  const auto s = load_text(kFile).space;
  // An orthonormal basis of span(E)'s complement from a full QR of E.
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(s.basis());
  const Eigen::MatrixXd full = qr.householderQ();
  const Eigen::MatrixXd complement = full.rightCols(4);
  ASSERT_LE((s.basis().transpose() * complement).cwiseAbs().maxCoeff(), 1e-14);
  const Eigen::Vector2d a(0.2, 0.1);
  const Eigen::VectorXd q = s.posture(a);
  const Eigen::VectorXd off = complement * Eigen::Vector4d(0.05, -0.03, 0.02, 0.04);
  EXPECT_LE((s.amplitudes(q + off) - a).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LE((s.project(q + off) - q).cwiseAbs().maxCoeff(), 1e-12);
  // A component along the span is kept: the projection is the orthogonal one.
  const Eigen::VectorXd along = q + s.basis() * Eigen::Vector2d(0.1, 0.0) + off;
  EXPECT_LE((s.amplitudes(along) - Eigen::Vector2d(0.3, 0.1)).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(Eigengrasps, PostureIsClampedToTheJointLimits) {
  const auto s = load_text(kFile).space;
  const Eigen::Vector2d a(1.5, 0.0);  // left_1 = 0.1 + 1.5 = 1.6 > 1.3
  const Eigen::VectorXd raw = s.posture_unclamped(a);
  EXPECT_DOUBLE_EQ(raw[0], 1.6);
  EXPECT_FALSE(s.within_joint_limits(raw));
  const Eigen::VectorXd q = s.posture(a);
  EXPECT_DOUBLE_EQ(q[0], 1.3);
  EXPECT_DOUBLE_EQ(q[1], 0.2 + 0.75);  // inside its limits: untouched
  EXPECT_TRUE(s.within_joint_limits(q));
  EXPECT_DOUBLE_EQ(s.clamp_amplitudes(a)[0], 0.8);
}

TEST(Eigengrasps, RenderReadsBackTheSameNumbers) {
  const auto f = load_text(kFile);
  const std::string text = planner::render_eigengrasps(f, test::gripper2f(), "a header\n\nsecond line");
  EXPECT_EQ(text.rfind("# a header\n#\n# second line\nformat:", 0), 0u);
  const auto g = load_text(text);
  EXPECT_EQ(g.space.origin(), f.space.origin());
  EXPECT_EQ(g.space.basis(), f.space.basis());
  EXPECT_EQ(g.space.amplitude_min(), f.space.amplitude_min());
  EXPECT_EQ(g.space.amplitude_max(), f.space.amplitude_max());
  EXPECT_EQ(g.space.names(), f.space.names());
  ASSERT_EQ(g.desired_contacts.size(), 1u);
  EXPECT_EQ(g.desired_contacts[0].position, f.desired_contacts[0].position);
}

TEST(Eigengrasps, ShippedGripperFileLoads) {
  const auto f = planner::load_eigengrasps(test::data("designs/gripper2f"), test::gripper2f());
  EXPECT_EQ(f.space.size(), 2);
  EXPECT_EQ(f.desired_contacts.size(), 15u);
  EXPECT_TRUE(f.space.within_joint_limits(f.space.posture(Eigen::Vector2d(0.5, 0.2))));
}

TEST(Eigengrasps, Sdm4fExampleLoads) {
  const model::HandModel m = model::load_design(test::data("designs/sdm4f"));
  const auto f = planner::load_eigengrasps(test::data("examples/eigengrasps/sdm4f.yaml"), m);
  EXPECT_EQ(f.space.size(), 2);
  EXPECT_EQ(f.desired_contacts.size(), 19u);
  // The origin is the springs' rest; the amplitude box stays inside the joint limits.
  const auto act = model::resolve_actuation(m, m.parameter_values());
  EXPECT_LE((f.space.origin() - act.rest).cwiseAbs().maxCoeff(), 1e-6);
  for (const double a : {-0.15, 1.2})
    for (const double b : {-0.78, 0.8}) EXPECT_TRUE(f.space.within_joint_limits(f.space.posture_unclamped(Eigen::Vector2d(a, b))));
}

TEST(Eigengrasps, BadInputNamesFileAndLine) {
  struct Case {
    std::string from, to;  // one edit of kFile
    int line;
    std::string says;
  };
  const std::vector<Case> cases = {
      {"format: eigenhand-eigengrasps/1", "format: eigenhand-eigengrasps/2", 1, "unsupported format"},
      {"design: gripper2f", "design: sdm4f", 2, "but the design is 'gripper2f'"},
      {"left_1: 0.1, left_2", "left_9: 0.1, left_2", 3, "unknown joint 'left_9'"},
      {"left_3: 0.05, right_1", "right_1", 3, "origin misses joint 'left_3'"},
      {"left_2: 0.2, left_3", "left_2: 1.4, left_3", 3, "outside the joint limits"},
      {"    min: -0.5", "    min: 0.8", 7, "min must be below max"},
      {"    min: -0.5", "    minimum: -0.5", 7, "unknown key 'minimum'"},
      {"{left_1: 1, left_2: 0.5, right_1: 1, right_2: 0.5}", "{left_1: 0}", 6, "is the zero vector"},
      {"{left_2: -0.3, left_3: 1, right_2: -0.3, right_3: 1.2}", "{left_1: 2, left_2: 1, right_1: 2, right_2: 1}", 9,
       "combination of the ones before it"},
      {"  - name: curl", "  - name: close", 9, "duplicate eigengrasp name"},
      {"    max: 0.4", "    max: 0.4\n    variance: 0.5", 5, "variance` for every eigengrasp or for none"},
      {"    max: 0.4", "    max: zero", 12, "expected a number, got 'zero'"},
      {"normal: [1, 0, 0]", "normal: [1, 0.1, 0]", 14, "unit vector"},
      {"link: left_3", "link: thumb", 14, "unknown link 'thumb'"},
      {"joints: {left_1: 1, left_2: 0.5", "joints: {left_1: 1, left_1: 0.5", 6, "duplicate key 'left_1'"},
      {"origin: {", "origin: [", 0, "YAML syntax error"},
  };
  for (const Case& c : cases) {
    const std::string text = test::replace_once(kFile, c.from, c.to);
    const io::InputError e = error_of(text);
    if (c.line > 0) {
      EXPECT_EQ(e.line(), c.line) << c.to << ": " << e.what();
    }
    EXPECT_NE(std::string(e.what()).find(c.says), std::string::npos) << c.to << ": " << e.what();
    EXPECT_NE(std::string(e.what()).find("eigengrasps.yaml:"), std::string::npos) << e.what();
  }
}

TEST(Eigengrasps, AmplitudeLimitsKeepEveryPostureFinite) {
  // +-1e308 on two eigengrasps sharing left_1 with opposite signs: q_m + E a
  // at the limits was inf - inf = NaN (fuzz_eigengrasps, regressions/eigengrasps).
  std::string text = test::replace_once(kFile, "    min: -0.5\n    max: 0.8", "    min: -1.0e308\n    max: 1.0e308");
  const io::InputError e = error_of(text);
  EXPECT_EQ(e.line(), 5) << e.what();
  EXPECT_EQ(e.reason(), "eigengrasps[0]: eigengrasp 'close': amplitudes in [min, max] take joint 'left_1' beyond any finite angle");
  // Large but finite reach still loads (posture() clamps it into the joint limits).
  const auto f = load_text(test::replace_once(kFile, "    min: -0.5\n    max: 0.8", "    min: -1.0e300\n    max: 1.0e300"));
  EXPECT_TRUE(f.space.posture(f.space.amplitude_max()).allFinite());
  // The constructor refuses such limits too, and a NaN posture is not within the limits.
  const auto& s = f.space;
  EXPECT_THROW(planner::EigengraspSpace(s.origin(), s.basis(), Eigen::Vector2d(-1e308, -1), Eigen::Vector2d(1e308, 1),
                                        s.joint_lower(), s.joint_upper()),
               std::invalid_argument);
  Eigen::VectorXd q = s.origin();
  q[2] = std::nan("");
  EXPECT_FALSE(s.within_joint_limits(q));
}
