// ActiveSetReuse (solvers/active_set_lsq.hpp): what the active set derives
// from a problem's A and E, kept from solve to solve, must give the numbers
// of solves without it, bit for bit, and must never serve a problem whose A
// or E differs from the one it derived from. On recorded QPs
// (tests/solvers/data: contact events and per-grasp QPs of closings of the
// SDM hand, and the degenerate pinch that takes the perturbed path), each
// under several objectives f (as a grasp's loads change only f), warm and
// cold, with and without the event QPs' shortcut.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "solvers/active_set_lsq.hpp"
#include "tests/solvers/recorded_qp.hpp"

namespace {

using eigenhand::solvers::ActiveSetReuse;
using eigenhand::solvers::ActiveSetSettings;
using eigenhand::solvers::LsqProblem;
using eigenhand::solvers::QpResult;
using eigenhand::solvers::QpStatus;
using eigenhand::solvers::solve_lsq_active_set;

LsqProblem read_qp(const std::string& name, Eigen::VectorXd* start) {
  return eigenhand::test::read_recorded_qp(std::string(EIGENHAND_DATA_DIR) + "/tests/solvers/data/" + name, start);
}

bool bitwise_equal(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return a.size() == b.size() && (a.size() == 0 || std::memcmp(a.data(), b.data(), sizeof(double) * a.size()) == 0);
}

void expect_same_solve(const QpResult& a, const QpResult& b) {
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.message, b.message);
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_TRUE(bitwise_equal(a.y, b.y));
  EXPECT_TRUE(bitwise_equal(a.lambda, b.lambda));
  EXPECT_EQ(std::memcmp(&a.objective, &b.objective, sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(&a.equality_residual, &b.equality_residual, sizeof(double)), 0);
}

// The objective's right-hand side moved as a load moves it: the recorded
// one, twice it, and it with a wrench added along each axis in turn.
std::vector<Eigen::VectorXd> load_objectives(const LsqProblem& p) {
  std::vector<Eigen::VectorXd> out = {p.f, 2.0 * p.f};
  const double scale = std::max(p.f.cwiseAbs().maxCoeff(), 1e-3);
  for (Eigen::Index i = 0; i < p.f.size(); ++i) {
    Eigen::VectorXd f = p.f;
    f[i] += (i % 2 ? -0.7 : 1.3) * scale;
    out.push_back(f);
  }
  return out;
}

}  // namespace

TEST(ActiveSetReuse, GivesTheNumbersOfSolvesWithoutItBitForBit) {
  ActiveSetReuse reuse;  // one for every problem below, in turn
  int problems = 0, solves = 0, perturbed = 0, optimal = 0;
  for (const char* name :
       {"event_qp_324.txt", "event_qp_216.txt", "closing_qp_243.txt", "closing_qp_297.txt", "pinch_qp_55.txt"}) {
    Eigen::VectorXd start;
    LsqProblem p = read_qp(name, &start);
    ++problems;
    Eigen::VectorXd last_y;
    for (const Eigen::VectorXd& f : load_objectives(p)) {
      p.f = f;
      for (const bool skip : {false, true})
        for (const int from : {0, 1, 2}) {  // cold, the recorded start, the last optimum (feasible: same E, b)
          SCOPED_TRACE(std::string(name) + " skip " + std::to_string(skip) + " start " + std::to_string(from));
          ActiveSetSettings s;
          s.skip_outside_span = skip;
          s.max_iterations = 20 * static_cast<int>(p.A.cols()) + 1000;
          const Eigen::VectorXd* w = from == 1 && start.size() ? &start : from == 2 && last_y.size() ? &last_y : nullptr;
          const QpResult plain = solve_lsq_active_set(p, s, w);
          const QpResult kept = solve_lsq_active_set(p, s, w, &reuse);
          expect_same_solve(plain, kept);
          ++solves;
          optimal += plain.status == QpStatus::optimal;
          perturbed += plain.message.find("perturbed") != std::string::npos;
          if (plain.status == QpStatus::optimal) last_y = plain.y;
        }
    }
    // Only f moved: derived once per problem.
    EXPECT_EQ(reuse.derivations(), problems) << name;
  }
  EXPECT_GT(solves, 200);
  EXPECT_GT(optimal, solves * 9 / 10);
  EXPECT_GT(perturbed, 0);  // the degenerate pinch's perturbed phases ran on the kept rows too
}

TEST(ActiveSetReuse, DerivesAnewWhenTheMatricesDiffer) {
  LsqProblem a = read_qp("closing_qp_243.txt", nullptr), b = read_qp("closing_qp_297.txt", nullptr);
  ActiveSetReuse reuse;
  const ActiveSetSettings s;
  expect_same_solve(solve_lsq_active_set(a, s), solve_lsq_active_set(a, s, nullptr, &reuse));
  EXPECT_EQ(reuse.derivations(), 1);
  // Another problem, then the first again: each derived anew.
  expect_same_solve(solve_lsq_active_set(b, s), solve_lsq_active_set(b, s, nullptr, &reuse));
  expect_same_solve(solve_lsq_active_set(a, s), solve_lsq_active_set(a, s, nullptr, &reuse));
  EXPECT_EQ(reuse.derivations(), 3);
  // One entry of A by its last bit, then one of E: both seen.
  LsqProblem c = a;
  c.A(3, c.A.cols() / 2) = std::nextafter(c.A(3, c.A.cols() / 2), 1e300);
  expect_same_solve(solve_lsq_active_set(c, s), solve_lsq_active_set(c, s, nullptr, &reuse));
  EXPECT_EQ(reuse.derivations(), 4);
  c.E(0, 1) = std::nextafter(c.E(0, 1), -1e300);
  expect_same_solve(solve_lsq_active_set(c, s), solve_lsq_active_set(c, s, nullptr, &reuse));
  EXPECT_EQ(reuse.derivations(), 5);
  // A non-finite entry is refused with it as without it, and the next
  // problem is solved as it would be alone.
  c.A(0, 0) = std::numeric_limits<double>::quiet_NaN();
  const QpResult refused = solve_lsq_active_set(c, s, nullptr, &reuse);
  EXPECT_EQ(refused.status, QpStatus::invalid_problem);
  EXPECT_EQ(refused.message, solve_lsq_active_set(c, s).message);
  c.A(0, 0) = std::numeric_limits<double>::infinity();
  EXPECT_EQ(solve_lsq_active_set(c, s, nullptr, &reuse).status, QpStatus::invalid_problem);
  expect_same_solve(solve_lsq_active_set(a, s), solve_lsq_active_set(a, s, nullptr, &reuse));
  // Other sizes (fewer columns): derived anew, sized anew.
  LsqProblem d = a;
  d.A.conservativeResize(Eigen::NoChange, a.A.cols() - 7);
  d.E.conservativeResize(Eigen::NoChange, a.E.cols() - 7);
  const QpResult alone = solve_lsq_active_set(d, s);
  ASSERT_NE(alone.status, QpStatus::invalid_problem) << alone.message;
  expect_same_solve(alone, solve_lsq_active_set(d, s, nullptr, &reuse));
}
