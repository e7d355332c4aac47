#include "solvers/householder_kernels.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace eigenhand::solvers::householder {

double make_reflector(double* x, int n, int stride) {
  double tail = 0.0;
  for (int i = 1; i < n; ++i) tail += x[i * stride] * x[i * stride];
  const double c0 = x[0];
  if (tail <= std::numeric_limits<double>::min()) {
    for (int i = 1; i < n; ++i) x[i * stride] = 0.0;
    return 0.0;  // x[0] is beta already
  }
  double beta = std::sqrt(c0 * c0 + tail);
  if (c0 >= 0.0) beta = -beta;
  const double scale = c0 - beta;
  for (int i = 1; i < n; ++i) x[i * stride] /= scale;
  x[0] = beta;
  return (beta - c0) / beta;
}

namespace {

// H x for the reflector whose essential part is v (n - 1 entries `vstride`
// apart), on x (n entries, contiguous): x -= tau v (v' x), v0 = 1.
void reflect(const double* v, int vstride, double tau, double* x, int n) {
  if (tau == 0.0) return;
  double t = x[0];
  for (int i = 1; i < n; ++i) t += v[i * vstride] * x[i];
  t *= tau;
  x[0] -= t;
  for (int i = 1; i < n; ++i) x[i] -= t * v[i * vstride];
}

}  // namespace

PivotedQr pivoted_qr(Block a, double* tau, int* perm, double* norms) {
  const int rows = a.rows, cols = a.cols, size = std::min(rows, cols);
  double* updated = norms;
  double* direct = norms + cols;
  double largest = 0.0;
  for (int j = 0; j < cols; ++j) {
    double s = 0.0;
    for (int i = 0; i < rows; ++i) s += a(i, j) * a(i, j);
    direct[j] = updated[j] = std::sqrt(s);
    largest = std::max(largest, direct[j]);
    perm[j] = j;
  }
  const double eps = std::numeric_limits<double>::epsilon();
  // Below this a remaining column counts as zero (Eigen's nonzero pivots).
  const double negligible = (largest * eps) * (largest * eps) / rows;
  const double downdate_limit = std::sqrt(eps);
  int nonzero = size;
  double max_pivot = 0.0;
  for (int k = 0; k < size; ++k) {
    int big = k;
    for (int j = k + 1; j < cols; ++j)
      if (updated[j] > updated[big]) big = j;
    if (nonzero == size && updated[big] * updated[big] < negligible * (rows - k)) nonzero = k;
    if (big != k) {
      std::swap_ranges(&a(0, k), &a(0, k) + rows, &a(0, big));
      std::swap(updated[k], updated[big]);
      std::swap(direct[k], direct[big]);
      std::swap(perm[k], perm[big]);
    }
    tau[k] = make_reflector(&a(k, k), rows - k, 1);
    max_pivot = std::max(max_pivot, std::abs(a(k, k)));
    for (int j = k + 1; j < cols; ++j) {
      reflect(&a(k, k), 1, tau[k], &a(k, j), rows - k);
      // The stable norm downdate of LAPACK's xGEQP3 (LAWN 176).
      if (updated[j] != 0.0) {
        double t = std::abs(a(k, j)) / updated[j];
        t = std::max((1.0 + t) * (1.0 - t), 0.0);
        const double ratio = updated[j] / direct[j];
        if (t * ratio * ratio <= downdate_limit) {
          double s = 0.0;
          for (int i = k + 1; i < rows; ++i) s += a(i, j) * a(i, j);
          direct[j] = updated[j] = std::sqrt(s);
        } else {
          updated[j] *= std::sqrt(t);
        }
      }
    }
  }
  const double threshold = max_pivot * eps * size;
  int rank = 0;
  for (int i = 0; i < nonzero; ++i) rank += std::abs(a(i, i)) > threshold;
  return PivotedQr{a, tau, perm, rank};
}

void apply_qt(const PivotedQr& f, double* x, int xcols, int ldx) {
  const int n = f.qr.rows, count = f.reflectors();
  for (int c = 0; c < xcols; ++c)
    for (int h = 0; h < count; ++h) reflect(&f.qr(h, h), 1, f.tau[h], x + c * ldx + h, n - h);
}

void apply_q(const PivotedQr& f, double* x, int xcols, int ldx) {
  const int n = f.qr.rows, count = f.reflectors();
  for (int c = 0; c < xcols; ++c)
    for (int h = count - 1; h >= 0; --h) reflect(&f.qr(h, h), 1, f.tau[h], x + c * ldx + h, n - h);
}

int min_norm_lsq_scratch(int rows, int cols) { return 2 * std::min(rows, cols) + 4 * cols; }

void min_norm_lsq(Block m, double* rhs, double* u, double* scratch, int* iscratch) {
  const int cols = m.cols, size = std::min(m.rows, m.cols);
  double* tau = scratch;
  double* ztau = tau + size;
  double* norms = ztau + size;  // 2 * cols
  double* z = norms + 2 * cols;
  double* tmp = z + cols;
  const PivotedQr f = pivoted_qr(m, tau, iscratch, norms);
  const int r = f.rank;
  for (int j = 0; j < cols; ++j) u[j] = 0.0;
  if (r == 0) return;
  // c = Q' rhs: its first r entries are all the solve reads, and reflectors
  // r.. touch only the entries below them.
  for (int h = 0; h < r; ++h) reflect(&m(h, h), 1, tau[h], rhs + h, m.rows - h);
  if (r < cols) {
    // Complete orthogonal decomposition: reflectors from the right turn the
    // trapezoid [R11 R12] (r x cols) into [T 0] Z, T upper triangular; Z_k
    // acts on coordinates k and r..cols-1, row k of R12 keeps its essential
    // part. Column k is swapped into position r-1 meanwhile, so that the
    // coordinates of Z_k are contiguous (as Eigen's decomposition does).
    const int w = cols - r + 1;
    for (int k = r - 1; k >= 0; --k) {
      if (k != r - 1) std::swap_ranges(&m(0, k), &m(0, k) + k + 1, &m(0, r - 1));
      ztau[k] = make_reflector(&m(k, r - 1), w, m.ld);
      if (k > 0 && ztau[k] != 0.0) {
        // Rows 0..k-1 of the same columns times Z_k.
        for (int i = 0; i < k; ++i) {
          double t = m(i, r - 1);
          for (int j = 1; j < w; ++j) t += m(i, r - 1 + j) * m(k, r - 1 + j);
          tmp[i] = t * ztau[k];
        }
        for (int i = 0; i < k; ++i) {
          m(i, r - 1) -= tmp[i];
          for (int j = 1; j < w; ++j) m(i, r - 1 + j) -= tmp[i] * m(k, r - 1 + j);
        }
      }
      if (k != r - 1) std::swap_ranges(&m(0, k), &m(0, k) + k + 1, &m(0, r - 1));
    }
  }
  // T z = c (upper triangular), then z <- Z' (z, 0) and u = P z.
  for (int i = r - 1; i >= 0; --i) {
    double t = rhs[i];
    for (int j = i + 1; j < r; ++j) t -= m(i, j) * z[j];
    z[i] = t / m(i, i);
  }
  for (int j = r; j < cols; ++j) z[j] = 0.0;
  if (r < cols) {
    const int w = cols - r + 1;
    for (int k = 0; k < r; ++k) {
      if (k != r - 1) std::swap(z[k], z[r - 1]);
      reflect(&m(k, r - 1), m.ld, ztau[k], z + r - 1, w);
      if (k != r - 1) std::swap(z[k], z[r - 1]);
    }
  }
  for (int i = 0; i < cols; ++i) u[f.perm[i]] = z[i];
}

}  // namespace eigenhand::solvers::householder
