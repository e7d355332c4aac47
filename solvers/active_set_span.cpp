#include "solvers/active_set_span.hpp"

#include <algorithm>
#include <cmath>

#include "solvers/householder_kernels.hpp"

namespace eigenhand::solvers::active_set_internal {

using Eigen::MatrixXd;
using Eigen::VectorXd;

// Bounds on the singular values of E_F (p x k) from its column-pivoted QR,
// E_F P = Q [R11 R12; 0 R22] (R11 r x r): sigma_r >= sigma_min(R11) >=
// |r_rr| / 2^r (Faddeev, Kublanovskaya and Faddeeva's bound for this
// pivoting), sigma_{r+1} <= ||R22||_F, and |r_11| <= sigma_1 <= ||R||_F.
// When they put sigma_r far above and sigma_{r+1} far below the SVD's rank
// threshold (1e-12 sigma_1), the rank is the SVD's, and the last p - r
// columns of Q are an orthonormal basis of null(E_F'), the space the SVD's
// right singular vectors span (to rounding: sigma_r >= 1e-6 sigma_1 keeps
// the two within about 1e-10). Writes that basis into ws.null_basis and
// returns r; -1 when the bounds decide nothing (the caller takes the SVD).
int certified_null_basis(const MatrixXd& E, Workspace& ws) {
  const int p = static_cast<int>(E.rows()), k = static_cast<int>(ws.free_set.size());
  MatrixXd& ef = ws.ef;
  ef.resize(p, k);
  for (int i = 0; i < k; ++i) ef.col(i) = E.col(ws.free_set[sz(i)]);
  ws.ef_tau.resize(std::min(p, k));
  ws.ef_norms.resize(2 * k);
  ws.ef_perm.resize(sz(k));
  const householder::PivotedQr qr = householder::pivoted_qr(householder::Block{ef.data(), p, k, p}, ws.ef_tau.data(), ws.ef_perm.data(), ws.ef_norms.data());
  const int size = std::min(p, k);
  double frobenius = 0.0;
  for (int j = 0; j < k; ++j)
    for (int i = 0; i <= std::min(j, size - 1); ++i) frobenius += qr.qr(i, j) * qr.qr(i, j);
  frobenius = std::sqrt(frobenius);
  const double r11 = size > 0 ? std::abs(qr.qr(0, 0)) : 0.0;
  if (!(r11 > 0.0)) return -1;
  int r = 0;
  while (r < size && std::abs(qr.qr(r, r)) > 1e-13 * r11) ++r;
  if (std::ldexp(std::abs(qr.qr(r - 1, r - 1)), -r) < 1e-6 * frobenius) return -1;
  double trailing = 0.0;
  for (int j = r; j < k; ++j)
    for (int i = r; i <= std::min(j, size - 1); ++i) trailing += qr.qr(i, j) * qr.qr(i, j);
  if (std::sqrt(trailing) > 1e-14 * r11) return -1;
  if (r == p) return r;
  MatrixXd& N = ws.null_basis;
  N.setZero(p, p - r);
  for (int c = 0; c < p - r; ++c) N(r + c, c) = 1.0;
  householder::apply_q(qr, N.data(), p - r, p);
  return r;
}

// Rejects (as the plain method would after trying it) each candidate j whose
// E_j has a part outside the span of E_F, N' E_j (N: null(E_F')), above 1e-8
// of its norm (norm2_j = ||E_j||^2): E_F d_F + E_j d_j = 0 forces d_j = 0, a
// step of rounding noise. Only where the QR certifies a rank of E_F below p.
void reject_outside_span(const MatrixXd& E, Workspace& ws, const Eigen::Ref<const VectorXd>& mu, double tol,
                         const VectorXd& norm2) {
  const Eigen::Index p = E.rows(), n = E.cols();
  const int rank = ws.free_set.empty() || p == 0 ? -1 : certified_null_basis(E, ws);
  if (rank < 0 || rank >= p) return;
  const MatrixXd& N = ws.null_basis;  // p x (p - rank), orthonormal columns
  for (Eigen::Index j = 0; j < n; ++j) {  // candidates: not passive or rejected, mu_j < -tol
    if (ws.passive[sz(j)] || ws.rejected[sz(j)] || !(mu[j] < -tol)) continue;
    double outside = 0.0;
    for (Eigen::Index c = 0; c < N.cols(); ++c) {
      double t = 0.0;  // N(:, c)' E_j
      for (Eigen::Index r = 0; r < p; ++r) t += ws.et_rows[sz(r * n + j)] * N(r, c);
      outside += t * t;
    }
    if (outside > 1e-16 * norm2[j]) ws.rejected[sz(j)] = 1;
  }
}

}  // namespace eigenhand::solvers::active_set_internal
