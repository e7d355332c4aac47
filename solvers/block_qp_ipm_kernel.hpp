// The interior-point method of solvers/block_qp_ipm.hpp, inside: its constants, the
// floored Cholesky, the per-block and shared state, and the Ipm class, whose
// per-block steps are in block_qp_ipm_blocks.cpp and whose shared steps and
// main loop are in block_qp_ipm.cpp. Internal to solvers/: nothing outside it includes it but the
// kernels' test (tests/solvers/test_block_qp_ipm_kernels.cpp).
#pragma once

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <limits>
#include <stdexcept>
#include <thread>
#include <utility>
#include <vector>

#include "solvers/block_qp_ipm.hpp"
#include "solvers/presolve.hpp"
#include "solvers/sparse_cholesky.hpp"

namespace eigenhand::solvers::ipm_detail {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;
// G = [A; M] of a block, stored by rows: G v is then dot products and G' v sums of rows, both over
// contiguous runs of one entry per generator.
using RowMatrixXd = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

constexpr Index kChunk = 16;     // blocks per partial sum (P <= 64): fixed, so sums do not depend on the thread count
constexpr Index kMaxChunksLargeP = 32;  // P > 64: at most this many chunks (each holds a dense P x P sum)
constexpr double kEta = 0.995;   // fraction of the step to the boundary
constexpr double kRank = kDependentRowThreshold;  // presolve: relative threshold for dependent Aeq rows and M rows
constexpr double kPivot = 1e-8;  // floor of a block equality-row pivot, relative to its diagonal entry
constexpr double kRegP = 1e-12, kRegX = 1e-12, kRegC = 1e-13;
constexpr double kStartShift = 1e-2;     // start: multipliers raised by at least this fraction of their gradient
constexpr double kRefine = 1e-6;         // refine a direction whose row error exceeds this fraction of the residual
constexpr double kZeroObjective = 1e-6;  // objectives below this fraction of the starting one count as zero
constexpr double kAcceptable = 100;      // acceptable gap: kAcceptable * tolerance (see the header)
constexpr int kStall = 5;        // iterations without a better acceptable point before stopping there
constexpr int kNoProgress = 30;  // iterations without halving the largest relative KKT error: numerical_error

inline double inf_norm(const VectorXd& v) { return v.size() ? v.cwiseAbs().maxCoeff() : 0.0; }

// Largest alpha in (0, 1] with v + alpha dv >= 0 (v > 0); entries with dv >= 0 never limit.
inline double max_step(const VectorXd& v, const VectorXd& dv) {
  return v.size() ? std::min(1.0, (dv.array() < 0).select(-v.array() / dv.array(), 1.0).minCoeff()) : 1.0;
}

// Small dense kernels of the block passes, on the lower triangles only (the blocks are a few
// rows by a few tens of columns, where the general product routines spend more on packing and
// dispatch than on arithmetic).
// R dot products x[r]'y of length n at once (R rows sharing the loads of y), each summed in the
// order of Eigen's vectorized dot product (Core/Redux.h: two packet accumulators, then one more
// packet, the horizontal sum, the scalar tail), so that each equals Map(x[r], n).dot(Map(y, n))
// bit for bit, whatever the packet size. Without packets, or below one packet, Eigen's dot itself.
template <int R>
inline void dots(const double* const* x, const double* y, Index n, double* out) {
  namespace ei = Eigen::internal;
  using Packet = ei::packet_traits<double>::type;
  constexpr Index ps = ei::unpacket_traits<Packet>::size;
  const Index end2 = n / (2 * ps) * (2 * ps), end = n / ps * ps;
  if (ps == 1 || end == 0) {
    for (int r = 0; r < R; ++r) out[r] = Eigen::Map<const VectorXd>(x[r], n).dot(Eigen::Map<const VectorXd>(y, n));
    return;
  }
  Packet a[R];
  if (end > ps) {
    Packet b[R];
    const Packet y0 = ei::ploadu<Packet>(y), y1 = ei::ploadu<Packet>(y + ps);
    for (int r = 0; r < R; ++r) a[r] = ei::pmul(ei::ploadu<Packet>(x[r]), y0), b[r] = ei::pmul(ei::ploadu<Packet>(x[r] + ps), y1);
    for (Index i = 2 * ps; i < end2; i += 2 * ps) {
      const Packet yi = ei::ploadu<Packet>(y + i), yj = ei::ploadu<Packet>(y + i + ps);
      for (int r = 0; r < R; ++r) {
        a[r] = ei::padd(a[r], ei::pmul(ei::ploadu<Packet>(x[r] + i), yi));
        b[r] = ei::padd(b[r], ei::pmul(ei::ploadu<Packet>(x[r] + i + ps), yj));
      }
    }
    for (int r = 0; r < R; ++r) a[r] = ei::padd(a[r], b[r]);
    if (end > end2) {
      const Packet ye = ei::ploadu<Packet>(y + end2);
      for (int r = 0; r < R; ++r) a[r] = ei::padd(a[r], ei::pmul(ei::ploadu<Packet>(x[r] + end2), ye));
    }
  } else {
    const Packet y0 = ei::ploadu<Packet>(y);
    for (int r = 0; r < R; ++r) a[r] = ei::pmul(ei::ploadu<Packet>(x[r]), y0);
  }
  for (int r = 0; r < R; ++r) {
    double sum = ei::predux(a[r]);
    for (Index i = end; i < n; ++i) sum += x[r][i] * y[i];
    out[r] = sum;
  }
}

// K = G diag(d) G' (lower triangle; the strict upper one is left zero), as dot products of G's
// rows (long: one entry per generator), which G's row-major storage keeps contiguous; four rows
// at a time against each G(c, :) d, the last one to three together (dots: the same bits as one
// G.row(r).dot at a time).
inline void gram_lower(const RowMatrixXd& G, const VectorXd& d, MatrixXd& K, VectorXd& gd) {
  const Index k = G.rows(), n = G.cols();
  K.setZero(k, k);
  const double* rows[4];
  double out[4];
  for (Index c = 0; c < k; ++c) {
    gd = G.row(c).transpose().cwiseProduct(d);
    Index r = c;
    for (; r + 4 <= k; r += 4) {
      for (int i = 0; i < 4; ++i) rows[i] = G.data() + (r + i) * n;
      dots<4>(rows, gd.data(), n, out);
      for (int i = 0; i < 4; ++i) K(r + i, c) = out[i];
    }
    const Index left = k - r;  // 0 to 3 rows
    for (Index i = 0; i < left; ++i) rows[i] = G.data() + (r + i) * n;
    if (left == 3) dots<3>(rows, gd.data(), n, out);
    if (left == 2) dots<2>(rows, gd.data(), n, out);
    if (left == 1) dots<1>(rows, gd.data(), n, out);
    for (Index i = 0; i < left; ++i) K(r + i, c) = out[i];
  }
}

// S += W'W on S's lower triangle (S is P x P, W is m x P).
inline void add_gram_lower(const MatrixXd& W, MatrixXd& S) {
  const Index m = W.rows(), P = W.cols();
  for (Index c = 0; c < P; ++c) {
    const double* wc = W.data() + c * m;
    for (Index r = c; r < P; ++r) {
      const double* wr = W.data() + r * m;
      double sum = 0;
      for (Index i = 0; i < m; ++i) sum += wr[i] * wc[i];
      S(r, c) += sum;
    }
  }
}

// Cholesky K = L L' (lower triangle of K read) in which pivot j is raised to floor[j] where it
// falls below it. Where the pivot is bounded below by floor[j] in exact arithmetic this only
// undoes rounding; elsewhere it is dynamic regularization (Altman & Gondzio 1999): only the pivots
// that are too small are perturbed, by at most floor[j]. Fails only on NaN or Inf.
class FloorCholesky {
 public:
  bool compute(const MatrixXd& K, const VectorXd& floor) {
    const Index k = K.rows();
    L_ = K;
    raised_ = 0;
    for (Index j = 0; j < k; ++j) {
      double d = L_(j, j) - L_.row(j).head(j).squaredNorm();
      if (!(d >= floor[j])) {
        if (std::isnan(d)) return false;
        d = floor[j], ++raised_;
      }
      const double ljj = std::sqrt(d);
      L_(j, j) = ljj;
      const Index below = k - j - 1;
      if (below > 0) {
        L_.col(j).tail(below).noalias() -= L_.bottomLeftCorner(below, j) * L_.row(j).head(j).transpose();
        L_.col(j).tail(below) /= ljj;
      }
    }
    return std::isfinite(L_.diagonal().sum());
  }
  template <typename T>
  void solve_in_place(T& b) const {  // K^-1 b
    L_.triangularView<Eigen::Lower>().solveInPlace(b);
    L_.triangularView<Eigen::Lower>().adjoint().solveInPlace(b);
  }
  // L^-1 [0; b] = [0; L22^-1 b] for b the last rows (the leading zero rows stay zero), in place on b.
  void solve_trailing_l_in_place(MatrixXd& b) const {
    const Index k = L_.rows(), m = b.rows(), cols = b.cols(), o = k - m;
    for (Index j = 0; j < m; ++j) {
      const double* lj = L_.data() + (o + j) * k + o;  // column o + j of L from row o
      const double inv = 1.0 / lj[j];
      for (Index c = 0; c < cols; ++c) {
        double* bc = b.data() + c * m;
        const double v = (bc[j] *= inv);
        if (v != 0)
          for (Index r = j + 1; r < m; ++r) bc[r] -= lj[r] * v;
      }
    }
  }
  template <typename T>
  T solve(T b) const {
    solve_in_place(b);
    return b;
  }
  int raised() const { return raised_; }

 private:
  MatrixXd L_;
  int raised_ = 0;
};

struct BlockState {
  VectorXd x, z, u, r;      // u = (y, w): multipliers of the Aeq rows, then of the residual rows
  VectorXd dx, dz, du, dr;  // direction (affine after pass 2, then combined)
  VectorXd rho, Rr, Rx;     // -(primal residual) + (0, Rr/2), r-stationarity -w - 2r, x-stationarity G'u + z
  VectorXd t_aff, t0, t1;   // K^-1 (right-hand sides): affine (later refinement), corrector, centering
  VectorXd xs;              // x of the best acceptable iterate (see the header), when one was kept
  FloorCholesky K;
  double regx = 0;        // delta_x
  bool reduced = false;   // dependent Aeq rows dropped: A, beq hold the independent ones
  bool rotated = false;   // residual rows reduced against Aeq: [Mr; 0], Br, ar replace M, B, a
  MatrixXd A, Br;
  // G = [A; M] (or [A; Mr; 0] when rotated), built once at the start: every pass multiplies by it.
  RowMatrixXd G;
  // Sparse shared system only: the parameters B has nonzero columns for, this block's
  // W'W over them, and where each of its lower-triangle entries sits in the values of S.
  std::vector<Index> cols;
  MatrixXd Sj;
  std::vector<Index> spos;
  VectorXd beq, ar;
};

// One chunk's partial sums and extrema; chunks are reduced in index order.
struct Acc {
  MatrixXd S;
  VectorXd v0, v1;
  double s0 = 0, s1 = 0, s2 = 0, f = 0, e = 0, primal = 0, dual = 0, dscale = 0, alpha = 1, xz_max = 0;
  long raised = 0;                // pivots raised to their floor
  long rotated = 0;               // blocks whose residual rows were reduced against Aeq
  bool ok = true, threw = false;  // every Cholesky succeeded; a worker caught an exception
  Index bad_block = -1;           // first block whose dependent equality rows contradict the others
  void reset(Index P, bool dense_s) { *this = Acc{}, S.setZero(dense_s ? P : 0, dense_s ? P : 0), v0.setZero(P), v1.setZero(P); }
  void add(const Acc& o) {
    if (S.size()) S += o.S;
    v0 += o.v0, v1 += o.v1, s0 += o.s0, s1 += o.s1, s2 += o.s2, f += o.f, e += o.e;
    raised += o.raised, rotated += o.rotated, xz_max = std::max(xz_max, o.xz_max);
    primal = std::max(primal, o.primal), dual = std::max(dual, o.dual);
    dscale = std::max(dscale, o.dscale), alpha = std::min(alpha, o.alpha), ok = ok && o.ok, threw = threw || o.threw;
    if (bad_block < 0) bad_block = o.bad_block;
  }
};

struct Scratch {
  MatrixXd K, W;
  VectorXd dinv, h, Rc, t, floor;
  VectorXd v;  // a product's operand, evaluated here instead of into a heap temporary
};

class Ipm {
 public:
  Ipm(const BlockQp& qp, const IpmSettings& s)
      : qp_(qp), s_(s), P_(qp.shared()), c_(qp.C.rows()), nb_(static_cast<Index>(qp.blocks.size())),
        chunk_(P_ <= 64 ? kChunk : std::max(kChunk, (nb_ + kMaxChunksLargeP - 1) / kMaxChunksLargeP)) {}
  BlockQpResult run();

 private:
  using BlockFn = void (Ipm::*)(Index, Acc&, Scratch&);
  // Runs fn on every block, chunk by chunk; threads take chunks round-robin and
  // only write their own chunk's Acc and their own blocks' state.
  Acc for_blocks(BlockFn fn) {
    const Index nchunks = (nb_ + chunk_ - 1) / chunk_;
    acc_.resize(static_cast<std::size_t>(nchunks));
    std::atomic<bool> ok{true};
    const int T = static_cast<int>(std::min<Index>(s_.threads, std::max<Index>(nchunks, 1)));
    auto work = [&](int t) {
      try {
        Scratch sc;
        for (Index c = t; c < nchunks; c += T) {
          Acc& a = acc_[static_cast<std::size_t>(c)];
          a.reset(P_, !sparse_);
          for (Index j = c * chunk_; j < std::min(nb_, (c + 1) * chunk_); ++j) (this->*fn)(j, a, sc);
        }
      } catch (...) {
        ok = false;
      }
    };
    std::vector<std::thread> pool;
    int started = 1;
    try {
      for (; started < T; ++started) pool.emplace_back(work, started);
    } catch (...) {  // could not start a thread: run its share here
    }
    work(0);
    for (int t = started; t < T; ++t) work(t);
    for (auto& th : pool) th.join();
    Acc tot;
    tot.reset(P_, !sparse_);
    for (const Acc& a : acc_) tot.add(a);
    tot.threw = !ok;  // the callers turn this into numerical_error
    return tot;
  }

  std::pair<const QpBlock&, BlockState&> at(Index j) {
    return {qp_.blocks[static_cast<std::size_t>(j)], st_[static_cast<std::size_t>(j)]};
  }
  // The block's data as the IPM sees it (after the presolve).
  static const MatrixXd& Aeq(const QpBlock& b, const BlockState& q) { return q.reduced ? q.A : b.Aeq; }
  static const VectorXd& beq(const QpBlock& b, const BlockState& q) { return q.reduced ? q.beq : b.beq; }
  static const MatrixXd& Bj(const QpBlock& b, const BlockState& q) { return q.rotated ? q.Br : b.B; }
  static const VectorXd& aj(const QpBlock& b, const BlockState& q) { return q.rotated ? q.ar : b.a; }
  // (D + delta_x)^-1; the factor pass also evaluates the dual residual Rx = G'u + z (zero at a
  // solution; G = BlockState::G), which the later passes of the iteration reuse (u, z unchanged).
  static void prepare(const BlockState& q, Scratch& s) { s.dinv = q.x.cwiseQuotient(q.z + q.regx * q.x); }
  void start_block(Index j, Acc& a, Scratch& s);
  void factor_block(Index j, Acc& a, Scratch& s);
  void affine_block(Index j, Acc& a, Scratch& s);
  void corrector_block(Index j, Acc& a, Scratch& s);
  void refine_block(Index j, Acc& a, Scratch& s);
  void back_substitute(const QpBlock& b, BlockState& q, Scratch& s, const VectorXd& t, const VectorXd& dp) const;
  bool factor_shared(const MatrixXd& S);
  // The sparse shared system: the pattern of S (choose_kkt), its values summed from the blocks'
  // Sj in block order (assemble_sparse_schur), H^-1 with either factor.
  bool choose_kkt();
  double assemble_sparse_schur();
  template <typename T>
  T h_solve(const T& b) const {
    if (sparse_) return Hs_.solve(b);
    return H_.solve(b);
  }
  void solve_shared(const VectorXd& Rp, const VectorXd& c_sum, const VectorXd& Rcl, const VectorXd& Rcu,
                    const VectorXd& El, const VectorXd& Eu, const VectorXd& EC);
  bool certify_infeasible(std::string* why);
  // The steps of run(): the shared start, one predictor-corrector step (its length), the result.
  double init_shared(Index* pairs, Index* block_pairs);
  void start_shared_slacks(double mu0, const VectorXd& g);  // g: the start's sum B'w
  double newton_step(const VectorXd& Rp, const VectorXd& f_v0, double s0, double mu, Index N, double primal);
  double take_step(double alpha_blocks);
  void finish(BlockQpResult& res, long rotated, long raised, const double kkt[3]);
  double shared_step() const {
    return std::min({max_step(sl_, dsl_), max_step(zl_, dzl_), max_step(su_, dsu_), max_step(zu_, dzu_)});
  }

  const BlockQp& qp_;
  const IpmSettings& s_;
  const Index P_, c_, nb_, chunk_;
  bool sparse_ = false;                // kkt = sparse_cholmod (choose_kkt)
  Eigen::SparseMatrix<double> Ssp_;    // lower triangle of S (then H) on its pattern
  VectorXd Sdiag_;                     // S's diagonal, before the barrier terms
  std::vector<Index> diag_pos_;        // where S's diagonal sits in Ssp_'s values
  SparseCholesky Hs_;
  std::vector<BlockState> st_;
  std::vector<Acc> acc_;
  // Shared part: slacks are 1 and multipliers 0 where a bound is infinite (masks ml_, mu_ = 0),
  // lf_, uf_ are the bounds with infinities replaced by 0, so masked products stay finite.
  VectorXd p_, nu_, sl_, zl_, su_, zu_, ml_, mu_, lf_, uf_, El_, Eu_, EC_;
  VectorXd dp_, dnu_, dsl_, dzl_, dsu_, dzu_;
  FloorCholesky H_, T_;
  double alpha_ = 0;     // step to apply to the blocks at the start of the next factor pass
  double sm_ = 0;        // sigma * mu of the corrector
  bool save_ = false;    // the affine pass keeps the blocks' x (the current iterate is the best acceptable)
  std::vector<double> h_;  // relative primal residual per iteration
};

}  // namespace eigenhand::solvers::ipm_detail
