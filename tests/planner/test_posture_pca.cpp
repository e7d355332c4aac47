// Eigengrasps by PCA (thesis ch. 3): synthetic postures in a known 2-D
// subspace plus small noise give that subspace back, with nearly all the
// variance in two components; the posture CSV's checks.
#include <gtest/gtest.h>

#include <Eigen/QR>
#include <cstdio>

#include "lib/io/input_error.hpp"
#include "lib/model/design_loader.hpp"
#include "lib/planner/random.hpp"
#include "lib/planner/posture_pca.hpp"
#include "tests/support/fixtures.hpp"
#include "tests/support/temp_files.hpp"

using namespace eigenhand;

namespace {

struct Synthetic {
  Eigen::VectorXd origin;
  Eigen::MatrixXd basis;     // 6 x 2, orthonormal
  Eigen::MatrixXd postures;  // N x 6
};

// N postures q = q0 + B a + noise, a uniform in [-0.3, 0.3]^2, noise normal
// with standard deviation `noise` (rad), all inside gripper2f's limits.
Synthetic synthetic(int n, double noise, std::uint64_t seed) {
  planner::Random rng(seed);
  Synthetic s;
  s.origin.resize(6);
  s.origin << 0.2, 0.3, 0.1, 0.25, 0.35, 0.05;
  Eigen::MatrixXd raw(6, 2);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 2; ++j) raw(i, j) = rng.uniform(-1, 1);
  s.basis = Eigen::HouseholderQR<Eigen::MatrixXd>(raw).householderQ() * Eigen::MatrixXd::Identity(6, 2);
  s.postures.resize(n, 6);
  for (int r = 0; r < n; ++r) {
    const Eigen::Vector2d a(rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3));
    Eigen::VectorXd q = s.origin + s.basis * a;
    for (int i = 0; i < 6; ++i) q[i] += noise * rng.normal();
    s.postures.row(r) = q.transpose();
  }
  return s;
}

std::string csv_of(const Eigen::MatrixXd& x, const std::vector<int>& column_order) {
  const auto& m = test::gripper2f();
  std::string out = "# synthetic postures\n";
  for (std::size_t c = 0; c < column_order.size(); ++c)
    out += (c ? "," : "") + m.joints[static_cast<std::size_t>(m.dof_joints[static_cast<std::size_t>(column_order[c])])].name;
  out += "\n";
  char buf[40];
  for (Eigen::Index r = 0; r < x.rows(); ++r) {
    for (std::size_t c = 0; c < column_order.size(); ++c) {
      std::snprintf(buf, sizeof buf, "%.17g", x(r, column_order[c]));
      out += (c ? ", " : "") + std::string(buf);
    }
    out += "\n";
  }
  return out;
}

}  // namespace

TEST(PosturePca, RecoversAKnownTwoDimensionalSubspace) {
  const Synthetic s = synthetic(500, 1e-4, 11);
  const planner::PcaFit f = planner::fit_eigengrasps(s.postures, 2, test::gripper2f());
  const Eigen::VectorXd angles = planner::principal_angles(f.eigengrasps.space.basis(), s.basis);
  ASSERT_EQ(angles.size(), 2);
  EXPECT_LT(angles.maxCoeff(), 1e-3) << angles.transpose();
  // Variance: a uniform amplitude in [-0.3, 0.3] has variance 0.03 per
  // component; the noise adds 1e-8 per dof. Two components explain all but
  // about 4e-8 / 0.06 of it.
  const double two = f.eigengrasps.variance[0] + f.eigengrasps.variance[1];
  EXPECT_GT(two, 0.9999);
  EXPECT_LT(two, 1.0);
  EXPECT_NEAR(f.eigenvalues.tail(4).sum() / f.total_variance, 1.0 - two, 1e-12);
  EXPECT_GE(f.eigenvalues[0], f.eigenvalues[1]);
  EXPECT_NEAR(f.eigenvalues[0], 0.03, 0.006);
  EXPECT_NEAR(f.eigenvalues[1], 0.03, 0.006);
  // Origin: the mean posture; amplitude limits: the recorded range (about +-0.3 each).
  EXPECT_LE((f.eigengrasps.space.origin() - s.origin).cwiseAbs().maxCoeff(), 0.03);
  for (int i = 0; i < 2; ++i) {
    EXPECT_LT(f.eigengrasps.space.amplitude_min()[i], -0.2);
    EXPECT_GT(f.eigengrasps.space.amplitude_max()[i], 0.2);
  }
  // Orthonormal components; each sign makes its largest entry positive.
  const Eigen::MatrixXd& b = f.eigengrasps.space.basis();
  EXPECT_LE((b.transpose() * b - Eigen::Matrix2d::Identity()).cwiseAbs().maxCoeff(), 1e-12);
  for (int i = 0; i < 2; ++i) {
    Eigen::Index at = 0;
    b.col(i).cwiseAbs().maxCoeff(&at);
    EXPECT_GT(b(at, i), 0);
  }
}

TEST(PosturePca, NoisierDataLeaveVarianceOutside) {
  // The check above is not vacuous: with noise 0.05 rad the third component
  // carries visible variance and two components explain clearly less.
  const Synthetic s = synthetic(500, 0.05, 12);
  const planner::PcaFit f = planner::fit_eigengrasps(s.postures, 2, test::gripper2f());
  EXPECT_LT(f.eigengrasps.variance[0] + f.eigengrasps.variance[1], 0.99);
  EXPECT_GT(planner::principal_angles(f.eigengrasps.space.basis(), s.basis).maxCoeff(), 1e-3);
}

TEST(PosturePca, PrincipalAnglesOfKnownSpans) {
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(3, 1), b = Eigen::MatrixXd::Zero(3, 1);
  a(0, 0) = 1;
  b(0, 0) = std::cos(0.25);
  b(1, 0) = std::sin(0.25);
  EXPECT_NEAR(planner::principal_angles(a, b)[0], 0.25, 1e-14);
  EXPECT_NEAR(planner::principal_angles(a, 3 * a)[0], 0.0, 1e-15);
}

TEST(PosturePca, CsvRoundTripAndFit) {
  const Synthetic s = synthetic(50, 1e-4, 13);
  test::TempDir dir;
  const std::string path = dir.write("postures.csv", csv_of(s.postures, {3, 0, 5, 1, 4, 2}));
  const planner::PostureTable t = planner::read_postures_csv(path, test::gripper2f());
  ASSERT_EQ(t.postures.rows(), 50);
  EXPECT_EQ(t.postures, s.postures);  // %.17g round-trips
  EXPECT_EQ(t.lines.front(), 3);
  // The fit written as a file reads back.
  planner::PcaFit f = planner::fit_eigengrasps(t.postures, 2, test::gripper2f());
  const std::string out = dir.write("fit.yaml", planner::render_eigengrasps(f.eigengrasps, test::gripper2f()));
  const planner::EigengraspFile g = planner::load_eigengrasps(out, test::gripper2f());
  EXPECT_EQ(g.space.basis(), f.eigengrasps.space.basis());
  EXPECT_EQ(g.space.origin(), f.eigengrasps.space.origin());
  EXPECT_EQ(g.variance, f.eigengrasps.variance);
}

TEST(PosturePca, OriginStaysInsideTheJointLimits) {
  // Three sdm4f postures with f1_1 at its upper limit 1.6: their mean is
  // 1.6000000000000003, and the file `fit -o` wrote had an origin
  // load_eigengrasps refuses (regressions/postures_csv).
  const model::HandModel m = model::load_design(test::data("designs/sdm4f"));
  const int f1_1 = m.joints[static_cast<std::size_t>(m.joint_index("f1_1"))].dof;
  Eigen::MatrixXd x = Eigen::MatrixXd::Zero(3, m.dofs());
  x.col(f1_1).setConstant(1.6);
  x.col((f1_1 + 1) % m.dofs()) << 0.0, 0.1, 0.2;
  x.col((f1_1 + 2) % m.dofs()) << 0.0, 0.0, 0.1;
  ASSERT_GT(x.col(f1_1).mean(), 1.6);
  const planner::PcaFit f = planner::fit_eigengrasps(x, 2, m);
  EXPECT_EQ(f.eigengrasps.space.origin()[f1_1], 1.6);
  test::TempDir dir;
  const std::string out = dir.write("fit.yaml", planner::render_eigengrasps(f.eigengrasps, m));
  EXPECT_NO_THROW(planner::load_eigengrasps(out, m));
  // The amplitude limits still cover every posture (relative to that origin).
  for (Eigen::Index r = 0; r < x.rows(); ++r) {
    const Eigen::VectorXd a = f.eigengrasps.space.amplitudes(x.row(r).transpose());
    for (int i = 0; i < 2; ++i) {
      EXPECT_GE(a[i], f.eigengrasps.space.amplitude_min()[i] - 1e-12);
      EXPECT_LE(a[i], f.eigengrasps.space.amplitude_max()[i] + 1e-12);
    }
  }
}

TEST(PosturePca, BadCsvNamesFileAndLine) {
  const std::string header = "left_1,left_2,left_3,right_1,right_2,right_3\n";
  const std::string row = "0.1,0.2,0.3,0.1,0.2,0.3\n";
  struct Case {
    std::string text;
    int line;
    std::string says;
  };
  const std::vector<Case> cases = {
      {"left_1,left_2,left_3,right_1,right_2,thumb\n" + row + row, 1, "column 'thumb' is not a joint"},
      {"left_1,left_2,left_3,right_1,right_2\n" + row + row, 1, "no column for joint 'right_3'"},
      {"left_1,left_1,left_3,right_1,right_2,right_3\n" + row + row, 1, "appears twice"},
      {header + row + "0.1,0.2,0.3,0.1,0.2\n", 3, "5 fields, the header has 6"},
      {header + row + "\n# a comment\n0.1,0.2,x,0.1,0.2,0.3\n", 5, "field 3 is not a finite number: 'x'"},
      {header + row + "0.1,0.2,nan,0.1,0.2,0.3\n", 3, "not a finite number"},
      {header + row + "0.1,0.2,1.5,0.1,0.2,0.3\n", 3, "'left_3' = 1.5 lies outside its limits ["},
      {header + row, 2, "needs at least 2 postures"},
      {"", 0, "empty file"},
  };
  test::TempDir dir;
  for (const Case& c : cases) {
    const std::string path = dir.write("p.csv", c.text);
    try {
      planner::read_postures_csv(path, test::gripper2f());
      ADD_FAILURE() << "no error for:\n" << c.text;
    } catch (const io::InputError& e) {
      EXPECT_EQ(e.line(), c.line) << e.what();
      EXPECT_NE(std::string(e.what()).find(c.says), std::string::npos) << e.what();
      EXPECT_EQ(e.file(), path);
    }
  }
}

TEST(PosturePca, RefusesTooManyComponentsForTheData) {
  const Synthetic s = synthetic(100, 0.0, 14);  // exactly 2-D
  EXPECT_THROW(planner::fit_eigengrasps(s.postures, 3, test::gripper2f()), std::invalid_argument);
  EXPECT_THROW(planner::fit_eigengrasps(s.postures, 0, test::gripper2f()), std::invalid_argument);
  EXPECT_THROW(planner::fit_eigengrasps(s.postures, 7, test::gripper2f()), std::invalid_argument);
  EXPECT_NO_THROW(planner::fit_eigengrasps(s.postures, 2, test::gripper2f()));
}

TEST(PosturePca, RefusesIdenticalPostures) {
  // Three copies of one sdm4f posture: the rounded mean differs from it by
  // an ulp, which passed for variance and gave a component with min == max
  // (fuzz_postures_csv, regressions/postures_csv).
  const model::HandModel m = model::load_design(test::data("designs/sdm4f"));
  Eigen::RowVectorXd q(8);
  q << 0.785398, 0.1, 1.1, 0.15, 1.0, 1.1, 0.9, 0.25;
  const Eigen::MatrixXd x = q.replicate(3, 1);
  try {
    planner::fit_eigengrasps(x, 1, m);
    ADD_FAILURE() << "identical postures fitted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "the postures are all the same: no variance to explain");
  }
}
