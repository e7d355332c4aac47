// The active-set solver's updated factorization of E_F' (solvers/passive_qr_update)
// against Eigen: after every change of the passive set, E_F' = Q [R; 0] with Q
// orthogonal and A_F Q as kept; the step and the multipliers equal those
// formed from Eigen's SVD; and where a rank is not clearly full the step
// declines (the solver then takes the pivoted path).
#include <gtest/gtest.h>

#include <string>

#include <Eigen/Dense>
#include <algorithm>
#include <random>
#include <vector>

#include "solvers/passive_qr_update.hpp"

using eigenhand::solvers::PassiveQr;

namespace {

Eigen::MatrixXd cols(const Eigen::MatrixXd& m, const std::vector<int>& F) {
  Eigen::MatrixXd out(m.rows(), static_cast<Eigen::Index>(F.size()));
  for (std::size_t i = 0; i < F.size(); ++i) out.col(static_cast<Eigen::Index>(i)) = m.col(F[i]);
  return out;
}

// The step of PassiveQr::step by another route: d0 the least-norm solution
// of E_F d0 = b - E_F y, Z an orthonormal basis of null(E_F) (SVD), u the
// least-squares solution of (A_F Z) u = f - A_F (y + d0); d = d0 + Z u.
Eigen::VectorXd svd_step(const Eigen::MatrixXd& EF, const Eigen::MatrixXd& AF, const Eigen::VectorXd& f,
                         const Eigen::VectorXd& b, const Eigen::VectorXd& y) {
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(EF, Eigen::ComputeFullV | Eigen::ComputeThinU);
  const Eigen::VectorXd d0 = svd.solve(Eigen::VectorXd(b - EF * y));
  const Eigen::Index rank = svd.rank();
  const Eigen::MatrixXd Z = svd.matrixV().rightCols(EF.cols() - rank);
  if (Z.cols() == 0) return d0;
  const Eigen::MatrixXd N = AF * Z;
  const Eigen::VectorXd u = N.jacobiSvd(Eigen::ComputeThinU | Eigen::ComputeThinV).solve(Eigen::VectorXd(f - AF * (y + d0)));
  return d0 + Z * u;
}

}  // namespace

// Random passive sets of random p x 40 blocks (the per-grasp sizes: 6 or 8
// joint rows, compiled with fixed sizes, and 5, read at run time; 6 wrench
// rows), changed by one column, several, or all at once: each sync is an
// update or a fresh factorization, and both must give the step of the SVD
// route.
TEST(PassiveQrUpdate, StepsAndMultipliersMatchTheSvdRouteAcrossUpdates) {
  for (const int p : {6, 8, 5}) {
    SCOPED_TRACE("p = " + std::to_string(p));
    std::mt19937 rng(2718);
    std::normal_distribution<double> nd;
    const int m = 6, n = 40, most = p + 8;  // passive columns kept: 1..most
    int steps = 0;
    for (int trial = 0; trial < 40; ++trial) {
      const Eigen::MatrixXd E = Eigen::MatrixXd::NullaryExpr(p, n, [&] { return nd(rng); });
      const Eigen::MatrixXd A = Eigen::MatrixXd::NullaryExpr(m, n, [&] { return nd(rng); });
      const Eigen::VectorXd f = Eigen::VectorXd::NullaryExpr(m, [&] { return nd(rng); });
      const Eigen::VectorXd b = Eigen::VectorXd::NullaryExpr(p, [&] { return nd(rng); });
      PassiveQr qr(p, m, n);
      std::vector<int> F;
      for (int change = 0; change < 60; ++change) {
        // Add or drop one column (mostly), or several; keep 1..14 passive.
        const int moves = change % 7 == 6 ? 3 : 1;
        for (int mv = 0; mv < moves; ++mv) {
          const bool grow = F.size() < 2 || (static_cast<int>(F.size()) < most && rng() % 2);
          if (grow) {
            int j;
            do j = static_cast<int>(rng() % n);
            while (std::binary_search(F.begin(), F.end(), j));
            F.insert(std::lower_bound(F.begin(), F.end(), j), j);
          } else {
            F.erase(F.begin() + static_cast<std::ptrdiff_t>(rng() % F.size()));
          }
        }
        ASSERT_TRUE(qr.sync(E, A, F));
        ASSERT_EQ(qr.size(), static_cast<int>(F.size()));
        const Eigen::MatrixXd EF = cols(E, F), AF = cols(A, F);
        const Eigen::Index k = EF.cols();
        Eigen::VectorXd y = Eigen::VectorXd::NullaryExpr(k, [&] { return std::abs(nd(rng)); });
        Eigen::VectorXd d = Eigen::VectorXd::Constant(k, 7.0);
        const bool ok = qr.step(A, f, E, b, y.data(), d.data());
        // Random Gaussian blocks: ranks are clear exactly when the shapes allow
        // full column rank of E_F' (k >= p) and of N (k - p <= 6).
        ASSERT_EQ(ok, k >= p && k - p <= m) << "k = " << k;
        if (!ok) {
          EXPECT_EQ(d, Eigen::VectorXd::Constant(k, 7.0));  // untouched
          continue;
        }
        ++steps;
        const Eigen::VectorXd expected = svd_step(EF, AF, f, b, y);
        EXPECT_LT((d - expected).norm(), 1e-10 * (1 + expected.norm())) << "trial " << trial << " change " << change;
        EXPECT_LT((EF * (y + d) - b).norm(), 1e-10 * (1 + b.norm()));
        // Multipliers of a gradient: the least-squares solution of E_F' lambda = g.
        const Eigen::VectorXd g = Eigen::VectorXd::NullaryExpr(k, [&] { return nd(rng); });
        Eigen::VectorXd lambda(p);
        qr.multipliers(g.data(), lambda);
        const Eigen::VectorXd lref = EF.transpose().colPivHouseholderQr().solve(g);
        EXPECT_LT((lambda - lref).norm(), 1e-10 * (1 + lref.norm()));
      }
    }
    EXPECT_GT(steps, 400);  // of the 2,400 passive sets, 448 (p = 8) to 1,117 (p = 5) allow full ranks
  }
}

// Rank-deficient blocks: E of rank 5 (E_F' never has full column rank), and
// two passive columns equal in E and A (their difference lies in the null
// space of E_F and of A_F, so N loses a rank): the step declines.
TEST(PassiveQrUpdate, DeclinesWhereARankIsNotClearlyFull) {
  std::mt19937 rng(99);
  std::normal_distribution<double> nd;
  const int p = 6, m = 6, n = 20;
  const Eigen::MatrixXd low = Eigen::MatrixXd::NullaryExpr(p, 5, [&] { return nd(rng); }) *
                              Eigen::MatrixXd::NullaryExpr(5, n, [&] { return nd(rng); });
  Eigen::MatrixXd E = Eigen::MatrixXd::NullaryExpr(p, n, [&] { return nd(rng); });
  Eigen::MatrixXd A = Eigen::MatrixXd::NullaryExpr(m, n, [&] { return nd(rng); });
  E.col(3) = E.col(11);
  A.col(3) = A.col(11);
  const Eigen::VectorXd f = Eigen::VectorXd::NullaryExpr(m, [&] { return nd(rng); });
  const Eigen::VectorXd b = Eigen::VectorXd::NullaryExpr(p, [&] { return nd(rng); });
  const std::vector<int> F{0, 2, 5, 7, 9, 13, 15, 17};
  std::vector<int> twins{1, 3, 4, 6, 8, 10, 11, 12};  // 3 and 11 equal
  Eigen::VectorXd y = Eigen::VectorXd::Ones(8), d(8);
  PassiveQr full(p, m, n), deficient(p, m, n);
  ASSERT_TRUE(full.sync(E, A, F));
  EXPECT_TRUE(full.step(A, f, E, b, y.data(), d.data()));  // the control: clear ranks
  ASSERT_TRUE(deficient.sync(low, A, F));
  EXPECT_FALSE(deficient.step(A, f, low, b, y.data(), d.data()));
  ASSERT_TRUE(full.sync(E, A, twins));  // all new: a fresh factorization
  EXPECT_FALSE(full.step(A, f, E, b, y.data(), d.data()));
  twins[6] = 14;  // 11 replaced (an update): the twins are gone, the ranks clear again
  std::sort(twins.begin(), twins.end());
  ASSERT_TRUE(full.sync(E, A, twins));
  EXPECT_TRUE(full.step(A, f, E, b, y.data(), d.data()));
}
