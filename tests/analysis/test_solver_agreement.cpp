// Two independent solvers on the same per-grasp QPs: the active-set method
// (solvers/active_set_lsq) and Ipopt, on random grasps that are feasible by
// construction (tests/support/feasible_grasps.hpp); plus the KKT conditions of
// the active-set optimum checked from the problem data alone.
#include <gtest/gtest.h>

#include "lib/analysis/equilibrium.hpp"
#include "tests/support/feasible_grasps.hpp"
#include "solvers/active_set_lsq.hpp"
#include "solvers/ipopt_qp.hpp"
#include "tests/support/fixtures.hpp"
#include "tests/support/kkt.hpp"
#include "tests/support/test_scale.hpp"

using namespace eigenhand;

namespace {

struct Case {
  model::ContactModel contact_model;
  int first_link, second_link;
  std::optional<double> tendon_force;
};
// How gtest shows a case (instead of the struct's bytes).
void PrintTo(const Case& c, std::ostream* os) {
  *os << model::to_string(c.contact_model) << " on links " << c.first_link << "," << c.second_link
      << (c.tendon_force ? ", fixed tension" : ", free tension");
}

class SolverAgreement : public ::testing::TestWithParam<Case> {};

}  // namespace

TEST_P(SolverAgreement, ActiveSetMeetsKktAndAgreesWithIpopt) {
  const Case c = GetParam();
  const auto& m = test::gripper2f();
  const auto act = model::resolve_actuation(m, m.parameter_values());
  testdata::FeasibleGraspSpec spec;
  spec.contacts = testdata::gripper2f_four_contact_spec(c.contact_model, c.first_link, c.second_link);
  spec.tendon_force = c.tendon_force;
  const int count = test::scaled(60, 16);  // EIGENHAND_TEST_SCALE: fewer grasps of the same family under the sanitizers
  const auto grasps = testdata::feasible_random_grasps(m, spec, count, 424242 + c.first_link);
  analysis::EquilibriumSettings s;
  s.tendon_force = c.tendon_force;
  blocks::GraspBlocks b;
  int compared = 0, positive = 0;
  for (const auto& g : grasps) {
    blocks::build_grasp_blocks(m, act, g, 8, b);
    const auto p = analysis::equilibrium_problem(m, b, s);
    const auto as = solvers::solve_lsq_active_set(p);
    ASSERT_EQ(as.status, solvers::QpStatus::optimal) << g.id << ": " << as.message;
    const auto kkt = test::lsq_kkt(p, as.y, as.lambda);
    const double bscale = p.b.cwiseAbs().maxCoeff();
    EXPECT_LT(kkt.primal, 1e-9 * bscale) << g.id;
    EXPECT_GT(kkt.min_mu, -1e-8 * kkt.grad_scale) << g.id;
    EXPECT_LT(kkt.complementarity, 1e-8 * kkt.grad_scale * (1 + as.y.cwiseAbs().maxCoeff())) << g.id;

    // Ipopt's stopping test is absolute in the objective's units; these
    // optima are 1e-9..1e-4 N^2, so Ipopt sees the objective scaled by 1e4
    // (a fixed factor: the minimizer is the same) and a tight tolerance.
    solvers::LsqProblem scaled = p;
    scaled.A *= 100.0;
    solvers::IpoptSettings tight;
    tight.tolerance = 1e-14;
    auto ip = solvers::solve_lsq_ipopt(scaled, tight);
    ip.objective = (p.A * ip.y - p.f).squaredNorm();
    ASSERT_EQ(ip.status, solvers::QpStatus::optimal) << g.id << ": " << ip.message;
    // Relative agreement of the optimal ||W G y||^2; at a zero optimum both
    // must be below the stability threshold's square.
    const double sum_nu = as.y.head(b.generators()).sum();
    const double floor = std::pow(m.stable_tolerance * sum_nu, 2);
    EXPECT_LE(std::abs(as.objective - ip.objective), 1e-6 * std::max(ip.objective, floor))
        << g.id << " active set " << as.objective << " ipopt " << ip.objective;
    ++compared;
    positive += ip.objective > floor;
  }
  EXPECT_EQ(compared, count);
  EXPECT_GT(2 * positive, count);  // the family mostly has strictly positive optima, where agreement means something
}

INSTANTIATE_TEST_SUITE_P(FourContactGrasps, SolverAgreement,
                         ::testing::Values(Case{model::ContactModel::pcwf, 2, 3, std::nullopt},
                                           Case{model::ContactModel::soft, 2, 3, std::nullopt},
                                           Case{model::ContactModel::pcwf, 1, 3, 0.05},
                                           Case{model::ContactModel::soft, 1, 3, 0.05}),
                         [](const ::testing::TestParamInfo<Case>& i) {  // a stable name, not the struct's bytes
                           return std::string(model::to_string(i.param.contact_model)) + "_links_" +
                                  std::to_string(i.param.first_link) + "_" + std::to_string(i.param.second_link) +
                                  (i.param.tendon_force ? "_fixed_tension" : "_free_tension");
                         });
