#include "solvers/passive_qr_update.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "solvers/householder_kernels.hpp"

namespace eigenhand::solvers {

namespace {

// Updates between two fresh factorizations (bounds the rotations' drift from
// orthogonality), and the most columns that change in one sync by updating.
constexpr int kMaxUpdates = 48;
constexpr int kMaxChanges = 4;
// A rank counts as clear when the smallest singular value's lower bound
// exceeds the pivoted QR's rank threshold (eps * size * its largest pivot,
// at most eps * size * ||M||_F) by this factor.
constexpr double kRankMargin = 1e4;

std::size_t at(int i) { return static_cast<std::size_t>(i); }

// The rotation [c s; -s c] that maps (a, b) to (h, 0); false when b = 0.
bool givens(double a, double b, double& c, double& s) {
  if (b == 0.0) return false;
  double h = std::sqrt(a * a + b * b);
  if (!(h > 0.0 && h <= std::numeric_limits<double>::max())) h = std::hypot(a, b);  // the squares under- or overflowed
  c = a / h;
  s = b / h;
  return true;
}

// Columns x, y (n entries each) <- (c x + s y, -s x + c y).
void rotate(double* x, double* y, int n, double c, double s) {
  for (int i = 0; i < n; ++i) {
    const double t = x[i];
    x[i] = c * t + s * y[i];
    y[i] = -s * t + c * y[i];
  }
}

// x -= tau v (v' x) for the reflector of householder::make_reflector (v0 = 1,
// its essential part in v[1..n-1]).
void reflect(const double* v, double tau, double* x, int n) {
  if (tau == 0.0) return;
  double t = x[0];
  for (int i = 1; i < n; ++i) t += v[i] * x[i];
  t *= tau;
  x[0] -= t;
  for (int i = 1; i < n; ++i) x[i] -= t * v[i];
}

}  // namespace

PassiveQr::PassiveQr(int p, int m, int n)
    : p_(p), m_(m), cap_(p > 0 ? std::min(n, p + m + 2) : 0), span_(std::max({cap_, p_, m_})) {
  if (p_ == 0) return;
  rows_.reserve(at(cap_));
  anorm2_.reserve(at(cap_));
  Q_.resize(at(cap_ * cap_));
  AQ_.resize(at(m_ * cap_));
  R_.resize(at((p_ + 1) * p_));
  work_.resize(at(4 * span_ + m_ * cap_));
}

// The per-grasp sizes of the shipped hands (6 or 8 equality rows, the
// joints; 6 objective rows, the wrench) compiled with fixed loop lengths
// (P, M > 0): the same operations in the same order, unrolled. P = M = 0
// reads them at run time.
void PassiveQr::insert(const Eigen::MatrixXd& E, const Eigen::MatrixXd& A, int column) {
  if (p_ == 6 && A.rows() == 6) insert_sized<6, 6>(E, A, column);
  else if (p_ == 8 && A.rows() == 6) insert_sized<8, 6>(E, A, column);
  else insert_sized<0, 0>(E, A, column);
}

void PassiveQr::remove(int position) {
  if (p_ == 6 && m_ == 6) remove_sized<6, 6>(position);
  else if (p_ == 8 && m_ == 6) remove_sized<8, 6>(position);
  else remove_sized<0, 0>(position);
}

bool PassiveQr::step(const Eigen::MatrixXd& A, const Eigen::VectorXd& f, const Eigen::MatrixXd& E,
                     const Eigen::VectorXd& b, const double* y, double* step) {
  if (p_ == 6 && A.rows() == 6) return step_sized<6, 6>(A, f, E, b, y, step);
  if (p_ == 8 && A.rows() == 6) return step_sized<8, 6>(A, f, E, b, y, step);
  return step_sized<0, 0>(A, f, E, b, y, step);
}

template <int P, int M>
void PassiveQr::insert_sized(const Eigen::MatrixXd& E, const Eigen::MatrixXd& A, int column) {
  const int p = P > 0 ? P : p_;  // the fixed size where there is one
  const int k = size();
  const int pos = static_cast<int>(std::lower_bound(rows_.begin(), rows_.end(), column) - rows_.begin());
  // Q gains a zero row at pos and the unit column e_pos; A_F Q the column A_j.
  for (int c = 0; c < k; ++c) {
    std::copy_backward(&q(pos, c), &q(k, c), &q(k + 1, c));
    q(pos, c) = 0.0;
  }
  for (int i = 0; i <= k; ++i) q(i, k) = 0.0;
  q(pos, k) = 1.0;
  const int am = M > 0 ? M : static_cast<int>(A.rows());
  double norm2 = 0.0;
  for (int i = 0; i < am; ++i) {
    aq(i, k) = A(i, column);
    norm2 += aq(i, k) * aq(i, k);
  }
  anorm2_.insert(anorm2_.begin() + pos, norm2);
  // The new row of E_F' (row k of R's extension), zeroed against R's rows.
  double* w = work_.data();
  for (int l = 0; l < p; ++l) w[l] = E(l, column);
  const int rrows = std::min(k, p);
  for (int j = 0; j < rrows; ++j) {
    double c, s;
    if (!givens(r(j, j), w[j], c, s)) continue;
    for (int l = j; l < p; ++l) {
      const double t = r(j, l);
      r(j, l) = c * t + s * w[l];
      w[l] = -s * t + c * w[l];
    }
    w[j] = 0.0;
    rotate(&q(0, j), &q(0, k), k + 1, c, s);
    rotate(&aq(0, j), &aq(0, k), am, c, s);
  }
  if (k < p)  // fewer rows than p: the rest of the new row is R's row k
    for (int l = 0; l < p; ++l) r(k, l) = l < k ? 0.0 : w[l];
  rows_.insert(rows_.begin() + pos, column);
  ++updates_;
}

template <int P, int M>
void PassiveQr::remove_sized(int pos) {
  const int p = P > 0 ? P : p_;
  const int k = size();
  const int rrows = std::min(k, p);
  for (int l = 0; l < p; ++l) r(rrows, l) = 0.0;  // the row the rotations fill
  // Rotations of adjacent columns, from the last, turn row pos of Q into
  // (+-1, 0, ..., 0); R becomes upper Hessenberg.
  const int am = M > 0 ? M : m_;
  for (int i = k - 2; i >= 0; --i) {
    double c, s;
    if (!givens(q(pos, i), q(pos, i + 1), c, s)) continue;
    rotate(&q(0, i), &q(0, i + 1), k, c, s);
    q(pos, i + 1) = 0.0;
    rotate(&aq(0, i), &aq(0, i + 1), am, c, s);
    if (i < rrows)
      for (int l = i; l < p; ++l) {
        const double t = r(i, l);
        r(i, l) = c * t + s * r(i + 1, l);
        r(i + 1, l) = -s * t + c * r(i + 1, l);
      }
  }
  // Drop Q's row pos and first column, A_F Q's first column and R's first
  // row: what remains factors E_F' without that row.
  for (int c = 0; c + 1 < k; ++c) {
    std::copy(&q(0, c + 1), &q(pos, c + 1), &q(0, c));
    std::copy(&q(pos + 1, c + 1), &q(k, c + 1), &q(pos, c));
  }
  std::copy(&aq(0, 1), &aq(0, k), &aq(0, 0));
  for (int i = 0; i < rrows; ++i)
    for (int l = 0; l < p; ++l) r(i, l) = r(i + 1, l);
  rows_.erase(rows_.begin() + pos);
  anorm2_.erase(anorm2_.begin() + pos);
  ++updates_;
}

bool PassiveQr::sync(const Eigen::MatrixXd& E, const Eigen::MatrixXd& A, const std::vector<int>& F) {
  if (p_ == 0 || static_cast<int>(F.size()) > cap_) {
    reset();
    return false;
  }
  // One merge of the two increasing lists: the positions to delete, the
  // columns to add (up to kMaxChanges of both).
  int drop[kMaxChanges], add[kMaxChanges];
  int drops = 0, adds = 0;
  bool many = rows_.empty();
  for (std::size_t i = 0, j = 0; !many && (i < rows_.size() || j < F.size());) {
    if (j == F.size() || (i < rows_.size() && rows_[i] < F[j])) {
      many = drops + adds == kMaxChanges;
      if (!many) drop[drops++] = static_cast<int>(i);
      ++i;
    } else if (i == rows_.size() || F[j] < rows_[i]) {
      many = drops + adds == kMaxChanges;
      if (!many) add[adds++] = F[j];
      ++j;
    } else {
      ++i, ++j;
    }
  }
  if (many || updates_ + drops + adds > kMaxUpdates) {
    reset();
    for (const int j : F) insert(E, A, j);
    updates_ = 0;
    return true;
  }
  for (int i = drops - 1; i >= 0; --i) remove(drop[i]);
  for (int i = 0; i < adds; ++i) insert(E, A, add[i]);
  return true;
}

// Whether the upper triangle T (size x size, column stride ld) is clearly of
// full rank: a lower bound of its smallest singular value above
// kRankMargin * eps * scale. The bound: sigma_min >= 1 / (sqrt(size)
// ||T^-1||_inf), and ||T^-1||_inf <= ||M^-1||_inf = max(M^-1 1) for the
// comparison matrix M (|T_ii| on the diagonal, -|T_ij| above it), whose
// inverse is nonnegative (Higham, Accuracy and Stability of Numerical
// Algorithms, 2nd ed., 8.3): one triangular solve.
bool PassiveQr::full_rank_clear(const double* t, int ld, int size, double scale) {
  double* x = work_.data();  // the first of work_'s vectors
  double largest = 0.0;
  for (int i = size - 1; i >= 0; --i) {
    const double d = std::abs(t[i + i * ld]);
    if (d == 0.0) return false;
    double v = 1.0;
    for (int j = i + 1; j < size; ++j) v += std::abs(t[i + j * ld]) * x[j];
    x[i] = v / d;
    largest = std::max(largest, x[i]);
  }
  if (!std::isfinite(largest)) return false;
  return 1.0 > largest * std::sqrt(static_cast<double>(size)) * kRankMargin * std::numeric_limits<double>::epsilon() * scale;
}

template <int P, int M>
bool PassiveQr::step_sized(const Eigen::MatrixXd& A, const Eigen::VectorXd& f, const Eigen::MatrixXd& E,
                           const Eigen::VectorXd& b, const double* y, double* step) {
  const int k = size(), p = P > 0 ? P : p_, am = M > 0 ? M : static_cast<int>(A.rows()), nk = k - p;
  if (k < p || nk > am) return false;  // E_F' or N cannot have full column rank
  double rnorm = 0.0;
  for (int j = 0; j < p; ++j)
    for (int i = 0; i <= j; ++i) rnorm += r(i, j) * r(i, j);
  const double size_scale = static_cast<double>(std::max(k, p));
  if (!full_rank_clear(R_.data(), p_ + 1, p, size_scale * std::sqrt(rnorm))) return false;
  double* cv = work_.data() + span_;  // [v; u], k entries
  double* rhs = cv + span_;            // b - E_F y (p entries), then z (nk)
  double* target = rhs + span_;        // m entries
  double* nblock = target + span_;
  for (int c = 0; c < p; ++c) rhs[c] = b[c];
  for (int i = 0; i < k; ++i) {
    const double* e = E.data() + static_cast<std::ptrdiff_t>(rows_[at(i)]) * p;
    for (int c = 0; c < p; ++c) rhs[c] -= e[c] * y[i];
  }
  for (int i = 0; i < p; ++i) {  // R' v = b - E_F y
    double t = rhs[i];
    for (int j = 0; j < i; ++j) t -= r(j, i) * cv[j];
    cv[i] = t / r(i, i);
  }
  if (nk > 0) {
    // u minimizes ||N u + r0||, N = (A_F Q)_{p+1..k}, r0 = A_F y - f + (A_F Q)_{1..p} v.
    for (int row = 0; row < am; ++row) target[row] = -f[row];
    for (int i = 0; i < k; ++i) {
      const double* a = A.data() + static_cast<std::ptrdiff_t>(rows_[at(i)]) * am;
      for (int row = 0; row < am; ++row) target[row] += a[row] * y[i];
    }
    for (int row = 0; row < am; ++row) {
      double t = target[row];
      for (int i = 0; i < p; ++i) t += aq(row, i) * cv[i];
      target[row] = -t;
    }
    double anorm = 0.0;  // ||A_F Q||_F^2 = ||A_F||_F^2
    for (int i = 0; i < k; ++i) anorm += anorm2_[at(i)];
    for (int j = 0; j < nk; ++j)
      for (int row = 0; row < am; ++row) nblock[row + j * am] = aq(row, p + j);
    // Householder QR of N, its reflectors applied to the target as they are
    // made; no pivoting: the rank must be clearly full, whatever the order.
    for (int j = 0; j < nk; ++j) {
      double* v = nblock + j + j * am;
      const double t = householder::make_reflector(v, am - j, 1);
      for (int l = j + 1; l < nk; ++l) reflect(v, t, nblock + j + l * am, am - j);
      reflect(v, t, target + j, am - j);
    }
    if (!full_rank_clear(nblock, am, nk, size_scale * std::sqrt(anorm))) return false;
    for (int i = nk - 1; i >= 0; --i) {
      double t = target[i];
      for (int j = i + 1; j < nk; ++j) t -= nblock[i + j * am] * cv[p + j];
      cv[p + i] = t / nblock[i + i * am];
    }
  }
  for (int i = 0; i < k; ++i) step[i] = 0.0;  // d = Q [v; u]
  for (int j = 0; j < k; ++j) {
    const double* col = &q(0, j);
    for (int i = 0; i < k; ++i) step[i] += col[i] * cv[j];
  }
  return true;
}

void PassiveQr::multipliers(const double* g, Eigen::VectorXd& lambda) {
  const int k = size(), p = p_;
  double* t = work_.data() + span_;
  for (int c = 0; c < p; ++c) {  // (Q' g)_1..p
    double v = 0.0;
    for (int i = 0; i < k; ++i) v += q(i, c) * g[i];
    t[c] = v;
  }
  for (int i = p - 1; i >= 0; --i) {  // R lambda = (Q' g)_1..p
    double v = t[i];
    for (int j = i + 1; j < p; ++j) v -= r(i, j) * lambda[j];
    lambda[i] = v / r(i, i);
  }
}

}  // namespace eigenhand::solvers
