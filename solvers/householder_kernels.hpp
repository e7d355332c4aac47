// Householder kernels on small column-major blocks for the active-set solver
// (active_set_lsq.cpp): the column-pivoted QR and the minimum-norm least
// squares it solves at every passive-set step, on caller-owned storage.
//
// Why not Eigen's decompositions: at the per-grasp sizes (a 6 x 12 block, a
// dozen steps per QP) ColPivHouseholderQR and CompleteOrthogonalDecomposition
// spend most of their time in expression and size bookkeeping rather than in
// arithmetic. These loops do the same arithmetic with the same rules: the
// pivot is the column of largest downdated norm (LAPACK's xGEQP3 downdate, as
// Eigen 3.4 does), the rank counts the diagonal entries above
// eps * min(rows, cols) times the largest one (Eigen's default threshold),
// and the reflectors follow Eigen's makeHouseholder convention, so the
// solutions agree with Eigen's to rounding.
#pragma once

namespace eigenhand::solvers::householder {

// A column-major view: entry (i, j) at data[i + j * ld].
struct Block {
  double* data = nullptr;
  int rows = 0, cols = 0, ld = 0;
  double& operator()(int i, int j) const { return data[i + j * ld]; }
};

// Reflector H = I - tau v v', v = (1, x[1..n-1] / (x0 - beta)), with H x =
// (beta, 0, ..., 0); x (n entries `stride` apart) is overwritten by beta
// and the essential part of v. Returns tau (0: no reflection needed).
double make_reflector(double* x, int n, int stride);

// The result of pivoted_qr: reflectors below the diagonal of the block (their
// factors in tau), R on and above it, perm[i] the original column now at
// position i (A P = Q R), and the rank.
struct PivotedQr {
  Block qr;
  const double* tau = nullptr;
  const int* perm = nullptr;
  int rank = 0;
  int reflectors() const { return qr.rows < qr.cols ? qr.rows : qr.cols; }
};

// Column-pivoted Householder QR of `a` in place. tau needs min(rows, cols)
// entries, perm cols, norms 2 * cols.
PivotedQr pivoted_qr(Block a, double* tau, int* perm, double* norms);

// x <- Q' x and x <- Q x for x with qr.rows rows (its columns `ldx` apart).
void apply_qt(const PivotedQr& f, double* x, int xcols, int ldx);
void apply_q(const PivotedQr& f, double* x, int xcols, int ldx);

// Minimum-norm least squares: u (m.cols entries) minimizes ||M u - rhs|| and,
// among the minimizers, ||u|| (a complete orthogonal decomposition when M is
// rank deficient). M and rhs are overwritten; scratch holds
// min_norm_lsq_scratch(rows, cols) doubles, iscratch cols ints.
int min_norm_lsq_scratch(int rows, int cols);
void min_norm_lsq(Block m, double* rhs, double* u, double* scratch, int* iscratch);

}  // namespace eigenhand::solvers::householder
