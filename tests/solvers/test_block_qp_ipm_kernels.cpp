// The interior point's small per-block kernels (solvers/block_qp_ipm_kernel.hpp)
// against the plain Eigen expressions they replace, on seeded random blocks of the
// design QP's shapes (7 equality and 6 residual rows, tens to ~200 generators) and
// on edge shapes: the lower triangle of G D G', the Schur term W'W and the
// triangular solve of L W = [0; B].
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "solvers/block_qp_ipm_kernel.hpp"

namespace eigenhand::solvers::ipm_detail {
namespace {

MatrixXd random_matrix(Index r, Index c, std::mt19937& gen) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  MatrixXd a(r, c);
  for (Index j = 0; j < c; ++j)
    for (Index i = 0; i < r; ++i) a(i, j) = u(gen);
  return a;
}

// Largest entry of the lower triangle of a - b, relative to the largest of b.
double lower_error(const MatrixXd& a, const MatrixXd& b) {
  double err = 0, scale = 0;
  for (Index j = 0; j < b.cols(); ++j)
    for (Index i = j; i < b.rows(); ++i) err = std::max(err, std::abs(a(i, j) - b(i, j))), scale = std::max(scale, std::abs(b(i, j)));
  return err / std::max(scale, 1e-300);
}

TEST(BlockQpIpmKernels, GramLowerIsTheLowerTriangleOfGDGt) {
  std::mt19937 gen(11);
  std::uniform_real_distribution<double> pos(1e-6, 1e6);
  for (const Index k : {1, 2, 13}) {
    for (const Index n : {1, 3, 54, 189}) {
      MatrixXd G = random_matrix(k, n, gen);
      if (k > 1) G.row(k - 1).setZero();  // a zero row (a rotated block's dropped residual row)
      VectorXd d(n);
      for (Index i = 0; i < n; ++i) d[i] = pos(gen);  // the barrier diagonal spans many decades
      MatrixXd K;
      VectorXd gd;
      gram_lower(RowMatrixXd(G), d, K, gd);
      const MatrixXd plain = G * d.asDiagonal() * G.transpose();
      EXPECT_LE(lower_error(K, plain), 1e-14) << k << " x " << n;
      for (Index j = 1; j < k; ++j) EXPECT_EQ(K.col(j).head(j).norm(), 0.0);  // upper triangle left zero
      if (k > 1) EXPECT_EQ(K.row(k - 1).norm(), 0.0);  // the zero row gives exact zeros
    }
  }
}

// The four-row dot products keep the order of Eigen's own dot product: every entry of K equals
// G.row(r).dot(G.row(c) .* d) bit for bit, on every length around the packet boundaries.
TEST(BlockQpIpmKernels, GramLowerHasTheBitsOfRowDotProducts) {
  std::mt19937 gen(12);
  std::uniform_real_distribution<double> pos(1e-6, 1e6);
  for (const Index k : {1, 3, 4, 5, 7, 13}) {
    for (Index n = 0; n <= 19; ++n) {
      for (const Index nn : {n, n + 36, n + 170}) {
        const RowMatrixXd G = random_matrix(k, nn, gen);
        VectorXd d(nn);
        for (Index i = 0; i < nn; ++i) d[i] = pos(gen);
        MatrixXd K;
        VectorXd gd;
        gram_lower(G, d, K, gd);
        for (Index c = 0; c < k; ++c) {
          const Eigen::RowVectorXd gc = G.row(c).cwiseProduct(d.transpose());
          for (Index r = c; r < k; ++r) {
            const double plain = G.row(r).dot(gc);
            EXPECT_EQ(std::memcmp(&K(r, c), &plain, sizeof plain), 0) << k << " x " << nn << " at " << r << ", " << c;
          }
        }
      }
    }
  }
}

TEST(BlockQpIpmKernels, AddGramLowerAddsWtW) {
  std::mt19937 gen(12);
  for (const Index m : {1, 6}) {
    for (const Index P : {1, 12, 40}) {
      const MatrixXd W = random_matrix(m, P, gen);
      const MatrixXd S0 = random_matrix(P, P, gen);
      MatrixXd S = S0;
      add_gram_lower(W, S);
      EXPECT_LE(lower_error(S, S0 + W.transpose() * W), 1e-14) << m << " x " << P;
      for (Index j = 1; j < P; ++j) EXPECT_EQ((S - S0).col(j).head(j).norm(), 0.0);  // upper untouched
    }
  }
}

TEST(BlockQpIpmKernels, TrailingSolveEqualsTheFullForwardSolveOfZeroPaddedRows) {
  std::mt19937 gen(13);
  for (const Index e : {0, 1, 7}) {
    for (const Index m : {1, 6}) {
      const Index k = e + m;
      const MatrixXd X = random_matrix(k, k + 3, gen);
      const MatrixXd K = X * X.transpose() + 0.5 * MatrixXd::Identity(k, k);
      FloorCholesky L;
      ASSERT_TRUE(L.compute(K, VectorXd::Zero(k)));
      const MatrixXd B = random_matrix(m, 12, gen);
      MatrixXd padded = MatrixXd::Zero(k, 12);
      padded.bottomRows(m) = B;
      // L^-1 [0; B] from the factor's own K: L L' = K, so L^-1 [0; B] = L' K^-1 [0; B].
      const Eigen::LLT<MatrixXd> llt(K);
      const MatrixXd plain = llt.matrixL().solve(padded);
      EXPECT_LE(plain.topRows(e).norm(), 0.0);  // the leading rows of the plain solve are zero
      MatrixXd W = B;
      L.solve_trailing_l_in_place(W);
      EXPECT_LE((W - plain.bottomRows(m)).cwiseAbs().maxCoeff(), 1e-12 * plain.cwiseAbs().maxCoeff())
          << e << " + " << m;
    }
  }
}

}  // namespace
}  // namespace eigenhand::solvers::ipm_detail
