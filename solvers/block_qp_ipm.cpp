#include "solvers/block_qp_ipm.hpp"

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

#include "solvers/presolve.hpp"

namespace eigenhand::solvers {

bool IpmSettings::IsValid(std::string* why) const {
  auto fail = [why](const char* msg) { return (why ? (*why = msg, false) : false); };
  if (max_iterations < 1) return fail("max_iterations must be >= 1");
  if (!(tolerance > 0 && tolerance < 1)) return fail("tolerance must be in (0, 1)");
  if (!(max_seconds > 0) || !std::isfinite(max_seconds)) return fail("max_seconds must be finite and > 0");
  if (threads < 1 || threads > 256) return fail("threads must be in [1, 256]");
  return true;
}

namespace {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;

constexpr Index kChunk = 16;     // blocks per partial sum: fixed, so sums do not depend on the thread count
constexpr double kEta = 0.995;   // fraction of the step to the boundary
constexpr double kRank = kDependentRowThreshold;  // presolve: relative threshold for dependent Aeq rows and M rows
constexpr double kPivot = 1e-8;  // floor of a block equality-row pivot, relative to its diagonal entry
constexpr double kRegP = 1e-12, kRegX = 1e-12, kRegC = 1e-13;
constexpr double kZeroObjective = 1e-6;  // objectives below this fraction of the starting one count as zero
constexpr double kAcceptable = 100;      // acceptable gap: kAcceptable * tolerance (see the header)
constexpr int kStall = 5;        // iterations without a better acceptable point before stopping there
constexpr int kNoProgress = 30;  // iterations without halving the largest relative KKT error: numerical_error

double inf_norm(const VectorXd& v) { return v.size() ? v.cwiseAbs().maxCoeff() : 0.0; }

// Largest alpha in (0, 1] with v + alpha dv >= 0 (v > 0); entries with dv >= 0 never limit.
double max_step(const VectorXd& v, const VectorXd& dv) {
  return v.size() ? std::min(1.0, (dv.array() < 0).select(-v.array() / dv.array(), 1.0).minCoeff()) : 1.0;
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
  template <typename T>
  void solve_l_in_place(T& b) const {  // L^-1 b
    L_.triangularView<Eigen::Lower>().solveInPlace(b);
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
  VectorXd rho, Rr;         // -(primal residual) + (0, Rr/2), and r-stationarity -w - 2r
  VectorXd t_aff, t0, t1;   // K^-1 (right-hand sides): affine (later refinement), corrector, centering
  VectorXd xs;              // x of the best acceptable iterate (see the header), when one was kept
  FloorCholesky K;
  double regx = 0;        // delta_x
  bool reduced = false;   // dependent Aeq rows dropped: A, beq hold the independent ones
  bool rotated = false;   // residual rows reduced against Aeq: [Mr; 0], Br, ar replace M, B, a
  MatrixXd A, Mr, Br;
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
  void reset(Index P) { *this = Acc{}, S.setZero(P, P), v0.setZero(P), v1.setZero(P); }
  void add(const Acc& o) {
    S += o.S, v0 += o.v0, v1 += o.v1, s0 += o.s0, s1 += o.s1, s2 += o.s2, f += o.f, e += o.e;
    raised += o.raised, rotated += o.rotated, xz_max = std::max(xz_max, o.xz_max);
    primal = std::max(primal, o.primal), dual = std::max(dual, o.dual);
    dscale = std::max(dscale, o.dscale), alpha = std::min(alpha, o.alpha), ok = ok && o.ok, threw = threw || o.threw;
    if (bad_block < 0) bad_block = o.bad_block;
  }
};

struct Scratch {
  MatrixXd G, Gs, K, W;
  VectorXd Rx, dinv, h, Rc, t, floor;
};

class Ipm {
 public:
  Ipm(const BlockQp& qp, const IpmSettings& s)
      : qp_(qp), s_(s), P_(qp.shared()), c_(qp.C.rows()), nb_(static_cast<Index>(qp.blocks.size())) {}
  BlockQpResult run();

 private:
  using BlockFn = void (Ipm::*)(Index, Acc&, Scratch&);
  // Runs fn on every block, chunk by chunk; threads take chunks round-robin and
  // only write their own chunk's Acc and their own blocks' state.
  Acc for_blocks(BlockFn fn) {
    const Index nchunks = (nb_ + kChunk - 1) / kChunk;
    acc_.resize(static_cast<std::size_t>(nchunks));
    std::atomic<bool> ok{true};
    const int T = static_cast<int>(std::min<Index>(s_.threads, std::max<Index>(nchunks, 1)));
    auto work = [&](int t) {
      try {
        Scratch sc;
        for (Index c = t; c < nchunks; c += T) {
          Acc& a = acc_[static_cast<std::size_t>(c)];
          a.reset(P_);
          for (Index j = c * kChunk; j < std::min(nb_, (c + 1) * kChunk); ++j) (this->*fn)(j, a, sc);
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
    tot.reset(P_);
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
  // G, the dual residual Rx = Aeq'y + M'w + z (zero at a solution) and (D + delta_x)^-1.
  void prepare(const QpBlock& b, const BlockState& q, Scratch& s, bool need_rx = true) const {
    const MatrixXd& A = Aeq(b, q);
    s.G.resize(A.rows() + b.M.rows(), b.M.cols());
    s.G.topRows(A.rows()) = A;
    if (!q.rotated) {
      s.G.bottomRows(b.M.rows()) = b.M;
    } else {  // Mr holds the nonzero rows only
      s.G.middleRows(A.rows(), q.Mr.rows()) = q.Mr;
      s.G.bottomRows(b.M.rows() - q.Mr.rows()).setZero();
    }
    if (need_rx) s.Rx.noalias() = s.G.transpose() * q.u, s.Rx += q.z;
    s.dinv = q.x.cwiseQuotient(q.z + q.regx * q.x);
  }
  void start_block(Index j, Acc& a, Scratch& s);
  void factor_block(Index j, Acc& a, Scratch& s);
  void affine_block(Index j, Acc& a, Scratch& s);
  void corrector_block(Index j, Acc& a, Scratch& s);
  void refine_block(Index j, Acc& a, Scratch& s);
  void back_substitute(const QpBlock& b, BlockState& q, Scratch& s, const VectorXd& t, const VectorXd& dp) const;
  bool factor_shared(const MatrixXd& S);
  void solve_shared(const VectorXd& Rp, const VectorXd& c_sum, const VectorXd& Rcl, const VectorXd& Rcu,
                    const VectorXd& El, const VectorXd& Eu, const VectorXd& EC);
  bool certify_infeasible(std::string* why);
  // The steps of run(): the shared start, one predictor-corrector step (its length), the result.
  double init_shared(Index* pairs, Index* block_pairs);
  void start_shared_slacks(double mu0);
  double newton_step(const VectorXd& Rp, const VectorXd& f_v0, double s0, double mu, Index N);
  void finish(BlockQpResult& res, long rotated, long raised, const double kkt[3]);
  double shared_step() const {
    return std::min({max_step(sl_, dsl_), max_step(zl_, dzl_), max_step(su_, dsu_), max_step(zu_, dzu_)});
  }

  const BlockQp& qp_;
  const IpmSettings& s_;
  const Index P_, c_, nb_;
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

// Presolve, once per block (the rank tests are relative, kRank = 1e-10):
// 1. Aeq rows that a rank-revealing QR finds dependent (solvers/presolve.hpp; skipped for a block
//    whose rows are marked independent) are dropped once checked against the rest,
//    so the IPM sees a full-row-rank A. With A' = Q R (Q orthonormal, n x e), x_ln = Q R'^-1 beq
//    is the least-norm solution and every x with A x = beq has Q Q' x = x_ln.
// 2. So on the feasible set M x = M x_ln + M (I - Q Q') x: the part of M in the row space of A is
//    constant there. The residual rows are rewritten as U' (M (I - Q Q') x - B p - (a - M x_ln)),
//    U the orthogonal factor of a rank-revealing QR of M (I - Q Q'), whose rows below its rank are
//    set to exactly zero: the same residual norm for every feasible x, and G = [A; M] of full row
//    rank. (Planar blocks: joint torques are combinations of the in-plane wrench rows of G, and
//    joints with no contact beyond them give zero rows.) Only done when that rank is short.
// Then Mehrotra's start (N&W 14.2): x_ln, least-squares z of the x-stationarity, shifted
// positive, balanced.
void Ipm::start_block(Index j, Acc& a, Scratch&) {
  auto [b, q] = at(j);
  const Index m = b.M.rows(), n = b.M.cols();
  if (!b.independent_rows) {  // (the design assembly drops them itself and says so)
    const std::vector<Index> keep = independent_rows(b.Aeq, kRank);
    if (static_cast<Index>(keep.size()) < b.Aeq.rows()) q.reduced = true, q.A = b.Aeq(keep, Eigen::all), q.beq = b.beq(keep);
  }
  const MatrixXd& A = Aeq(b, q);
  const Index e = A.rows();  // <= n
  Eigen::HouseholderQR<MatrixXd> qa(n, e);
  MatrixXd Q(n, e);
  if (e > 0) qa.compute(A.transpose()), Q = qa.householderQ() * MatrixXd::Identity(n, e);
  const auto R = qa.matrixQR().topLeftCorner(e, e).triangularView<Eigen::Upper>();
  VectorXd c = beq(b, q);
  R.transpose().solveInPlace(c);
  VectorXd x = Q * c;  // x_ln
  const double scale = std::max({1.0, inf_norm(b.beq), b.Aeq.size() ? b.Aeq.cwiseAbs().maxCoeff() * inf_norm(x) : 0.0});
  if (q.reduced && inf_norm(b.Aeq * x - b.beq) > 1e-9 * scale && a.bad_block < 0) a.bad_block = j;
  const double mscale = m > 0 && n > 0 ? b.M.rowwise().norm().maxCoeff() : 0.0;
  if (mscale > 0) {
    MatrixXd Mp = b.M;
    if (e > 0) Mp.noalias() -= (b.M * Q) * Q.transpose();
    const Eigen::ColPivHouseholderQR<MatrixXd> qm(Mp);
    Index kr = 0;
    for (Index i = 0; i < std::min(m, n); ++i) kr += std::abs(qm.matrixQR()(i, i)) > kRank * mscale;
    if (kr < m) {
      const MatrixXd Ut = qm.householderQ().transpose();
      q.rotated = true, ++a.rotated;
      q.Mr.noalias() = Ut.topRows(kr) * Mp;  // the rows below are zero
      q.Br.noalias() = Ut * b.B;
      q.ar.noalias() = Ut * (b.a - b.M * x);
    }
  }
  // Residual r = M x - B p - a and the gradient M'w of the rows as the IPM sees them.
  auto residual = [&, &b = b, &q = q](const VectorXd& v) {  // init-captures: clang 14 cannot capture structured bindings
    VectorXd r = -(Bj(b, q) * p_ + aj(b, q));
    if (q.rotated) r.head(q.Mr.rows()) += q.Mr * v;
    else r += b.M * v;
    return r;
  };
  const VectorXd w = -2.0 * residual(x);
  const VectorXd Mw = q.rotated ? VectorXd(q.Mr.transpose() * w.head(q.Mr.rows())) : VectorXd(b.M.transpose() * w);
  VectorXd y = -(Q.transpose() * Mw);  // least squares of A'y = -M'w
  R.solveInPlace(y);
  VectorXd z = -(A.transpose() * y + Mw);
  if (n > 0) {
    // Shift by at least 1% of the natural scale (for z that of the gradient M'w: when the least-
    // squares z is ~0, e.g. for a square Aeq, a zero floor starts at mu ~ 1e-13 and stalls).
    auto shift = [](VectorXd& v, double sc) { v.array() += std::max(-1.5 * v.minCoeff(), 1e-2 * (sc > 0 ? sc : 1.0)); };
    shift(x, inf_norm(x)), shift(z, std::max(inf_norm(z), inf_norm(Mw)));
    const double xz = x.dot(z), dx = 0.5 * xz / z.sum(), dz = 0.5 * xz / x.sum();
    x.array() += dx, z.array() += dz;
  }
  q.x = x, q.z = z;
  // delta_x caps (D + delta_x)^-1 at 1e12 times the starting z/x: beyond that, rounding in the
  // Cholesky of K (entries ~ x/z of the basic variables) exceeds its O(1) pivots.
  q.regx = n > 0 ? kRegX * z.sum() / x.sum() : 0.0;
  q.r = residual(x);
  q.u.resize(e + m), q.u << y, -2.0 * q.r;
  q.dx.setZero(n), q.dz.setZero(n), q.du.setZero(e + m), q.dr.setZero(m);
  a.s0 += x.dot(z);
}

// Pass 1: take the last step, evaluate residuals, factor K_j, add the Schur
// contribution and the affine right-hand side B' (K^-1 rho)_w.
void Ipm::factor_block(Index j, Acc& a, Scratch& s) {
  auto [b, q] = at(j);
  const Index m = b.M.rows(), e = q.u.size() - m, k = e + m;
  if (alpha_ > 0) q.x += alpha_ * q.dx, q.z += alpha_ * q.dz, q.u += alpha_ * q.du, q.r += alpha_ * q.dr;
  prepare(b, q, s);
  q.Rr = -q.u.tail(m) - 2.0 * q.r;
  q.rho.noalias() = -(s.G * q.x);
  q.rho.head(e) += beq(b, q);
  q.rho.tail(m) += aj(b, q) + q.r;
  q.rho.tail(m).noalias() += Bj(b, q) * p_;
  a.primal = std::max(a.primal, inf_norm(q.rho));
  a.dual = std::max({a.dual, inf_norm(s.Rx), inf_norm(q.Rr)});
  a.dscale = std::max({a.dscale, inf_norm(q.u.tail(m)), inf_norm(q.z)});
  // What the residuals can move the objective by (see the stopping test in the header).
  a.e += q.u.cwiseAbs().dot(q.rho.cwiseAbs()) + q.x.cwiseAbs().dot(s.Rx.cwiseAbs()) + q.r.cwiseAbs().dot(q.Rr.cwiseAbs());
  q.rho.tail(m) += 0.5 * q.Rr;
  a.s0 += q.x.dot(q.z), a.f += q.r.squaredNorm();
  a.xz_max = std::max(a.xz_max, q.x.size() ? q.x.cwiseProduct(q.z).maxCoeff() : 0.0);
  a.v1.noalias() += Bj(b, q).transpose() * q.u.tail(m);
  s.Gs = s.G * s.dinv.cwiseSqrt().asDiagonal();
  s.K.setZero(k, k);
  s.K.selfadjointView<Eigen::Lower>().rankUpdate(s.Gs);
  s.K.diagonal().tail(m).array() += 0.5;
  // Pivot floors: a residual-row pivot is a diagonal entry of a Schur complement of
  // G D^-1 G' + diag(0, I/2), so >= 1/2 exactly; an equality-row pivot below kPivot times its
  // diagonal entry (a degenerate vertex, where the positive x do not span the rows of A and
  // rounding ~1e-16 max diag K swamps true pivots ~mu) is raised to that (dynamic regularization).
  s.floor.resize(k);
  s.floor.head(e) = kPivot * s.K.diagonal().head(e);
  s.floor.tail(m).setConstant(0.5);
  if (!q.K.compute(s.K, s.floor)) return void(a.ok = false);
  a.raised += q.K.raised();
  s.W.setZero(k, P_);
  s.W.bottomRows(m) = Bj(b, q);
  q.K.solve_l_in_place(s.W);
  a.S.noalias() += s.W.transpose() * s.W;
  // Affine scaling: complementarity right-hand side -x z, so h = Rx + (-x z) / x = Rx - z.
  s.h = s.Rx - q.z;
  q.t_aff = q.rho;
  q.t_aff.noalias() -= s.G * s.dinv.cwiseProduct(s.h);
  q.K.solve_in_place(q.t_aff);
  a.v0.noalias() += Bj(b, q).transpose() * q.t_aff.tail(m);
}

// Block Newton step for a shared step dp: du = t + K^-1 [0; B dp],
// dx = D^-1 (G' du + h), dr = (Rr - dw) / 2, dz = (Rc - z dx) / x.
void Ipm::back_substitute(const QpBlock& b, BlockState& q, Scratch& s, const VectorXd& t, const VectorXd& dp) const {
  const Index m = b.M.rows();
  q.du.setZero(q.u.size());
  q.du.tail(m).noalias() = Bj(b, q) * dp;
  q.K.solve_in_place(q.du);
  q.du += t;
  q.dx.noalias() = s.G.transpose() * q.du;
  q.dx = s.dinv.cwiseProduct(q.dx + s.h);
  q.dz = (s.Rc - q.z.cwiseProduct(q.dx)).cwiseQuotient(q.x);
  q.dr = 0.5 * (q.Rr - q.du.tail(m));
}

// Pass 2: the affine direction, its step length and complementarity sums; then
// the corrector right-hand side split into a sigma-free part (t0) and the part
// per unit of sigma*mu (t1), so that pass 3 needs no extra solve with K.
// The iterate is still the one pass 1 evaluated: the best acceptable one is kept here.
void Ipm::affine_block(Index j, Acc& a, Scratch& s) {
  auto [b, q] = at(j);
  const Index m = b.M.rows();
  if (save_) q.xs = q.x;
  prepare(b, q, s);
  s.Rc = -q.x.cwiseProduct(q.z);
  s.h = s.Rx - q.z;
  back_substitute(b, q, s, q.t_aff, dp_);
  a.alpha = std::min({a.alpha, max_step(q.x, q.dx), max_step(q.z, q.dz)});
  a.s0 += q.x.dot(q.z), a.s1 += q.x.dot(q.dz) + q.z.dot(q.dx), a.s2 += q.dx.dot(q.dz);
  s.Rc -= q.dx.cwiseProduct(q.dz);
  s.h = s.Rx + s.Rc.cwiseQuotient(q.x);
  q.t0 = q.rho;
  q.t0.noalias() -= s.G * s.dinv.cwiseProduct(s.h);
  q.K.solve_in_place(q.t0);
  a.v0.noalias() += Bj(b, q).transpose() * q.t0.tail(m);
  q.t1.noalias() = -(s.G * s.dinv.cwiseQuotient(q.x));
  q.K.solve_in_place(q.t1);
  a.v1.noalias() += Bj(b, q).transpose() * q.t1.tail(m);
}

// Pass 3: the combined predictor-corrector direction. Near the end D^-1 spans
// ~1e+-12 and the rounding in dx = D^-1 (G' du + h) leaves the linearized
// primal rows G dx - (0; B dp + dr) = -(residual) off by ~1e-10, which would
// stall primal feasibility there. So the pass also starts one step of
// iterative refinement of the whole Newton system: the block's primal row
// error e, t_e = K^-1 (-e) (in t_aff, no longer needed) and the sums
// B' t_e and B' dw for the shared row.
void Ipm::corrector_block(Index j, Acc& a, Scratch& s) {
  auto [b, q] = at(j);
  const Index m = b.M.rows();
  prepare(b, q, s);
  s.Rc = -q.x.cwiseProduct(q.z) - q.dx.cwiseProduct(q.dz);
  s.Rc.array() += sm_;
  s.h = s.Rx + s.Rc.cwiseQuotient(q.x);
  s.t = q.t0 + sm_ * q.t1;
  back_substitute(b, q, s, s.t, dp_);
  q.t_aff.noalias() = q.rho - s.G * q.dx;
  q.t_aff.tail(m) += q.dr - 0.5 * q.Rr;
  q.t_aff.tail(m).noalias() += Bj(b, q) * dp_;
  q.K.solve_in_place(q.t_aff);
  a.v0.noalias() += Bj(b, q).transpose() * q.t_aff.tail(m);
  a.v1.noalias() += Bj(b, q).transpose() * q.du.tail(m);
}

// Pass 4: the refinement for the shared correction dp (dual rows kept:
// ddx = D^-1 G' ddu, ddz = -D ddx, ddr = -ddw / 2), and the step length.
void Ipm::refine_block(Index j, Acc& a, Scratch& s) {
  auto [b, q] = at(j);
  const Index m = b.M.rows();
  prepare(b, q, s, false);
  s.t.setZero(q.u.size());
  s.t.tail(m).noalias() = Bj(b, q) * dp_;
  q.K.solve_in_place(s.t);
  s.t += q.t_aff;
  s.h.noalias() = s.G.transpose() * s.t;  // products kept out of coefficient-wise expressions: no temporaries
  s.h = s.dinv.cwiseProduct(s.h);
  q.dx += s.h, q.dz -= q.z.cwiseProduct(s.h).cwiseQuotient(q.x), q.du += s.t, q.dr -= 0.5 * s.t.tail(m);
  a.alpha = std::min({a.alpha, max_step(q.x, q.dx), max_step(q.z, q.dz)});
}

// H = S + bound barrier terms + delta_p I, and T = C H^-1 C' + delta I for the C rows. S is a sum
// of Gram matrices, so the pivots of H are at least its barrier and delta_p terms, those of T at
// least delta: the floors only undo rounding.
bool Ipm::factor_shared(const MatrixXd& S) {
  MatrixXd H = S;
  // delta_p from S (bounded by 2 sum B'B), not from the barrier terms, which grow like 1/mu.
  VectorXd floor = ml_.cwiseProduct(zl_).cwiseQuotient(sl_) + mu_.cwiseProduct(zu_).cwiseQuotient(su_);
  floor.array() += kRegP * (1.0 + (P_ ? S.diagonal().maxCoeff() : 0.0));
  H.diagonal() += floor;
  if (!H_.compute(H, floor)) return false;
  if (c_ == 0) return true;
  MatrixXd T = qp_.C * H_.solve(MatrixXd(qp_.C.transpose()));
  const double delta = kRegC * (1.0 + T.diagonal().maxCoeff());
  T.diagonal().array() += delta;
  return T_.compute(T, VectorXd::Constant(c_, delta));
}

// Shared direction for complementarity right-hand sides Rcl, Rcu of the bound
// slacks, given Rp-part rho_p and the block sum c_sum = sum B' (K^-1 rho)_w.
void Ipm::solve_shared(const VectorXd& Rp, const VectorXd& c_sum, const VectorXd& Rcl, const VectorXd& Rcu,
                       const VectorXd& El, const VectorXd& Eu, const VectorXd& EC) {
  const VectorXd q = ml_.cwiseProduct(Rcl - zl_.cwiseProduct(El)).cwiseQuotient(sl_) -
                     mu_.cwiseProduct(Rcu + zu_.cwiseProduct(Eu)).cwiseQuotient(su_);
  const VectorXd rho = Rp - c_sum + q;
  // [H -C'; C 0] (dp, dnu) = (rho, -EC): dnu from the Schur complement T, then dp.
  dnu_ = c_ ? T_.solve(VectorXd(-EC - qp_.C * H_.solve(rho))) : VectorXd(0);
  dp_ = c_ ? H_.solve(VectorXd(rho + qp_.C.transpose() * dnu_)) : H_.solve(rho);
  dsl_ = ml_.cwiseProduct(dp_ + El);
  dzl_ = ml_.cwiseProduct(Rcl - zl_.cwiseProduct(dsl_)).cwiseQuotient(sl_);
  dsu_ = -mu_.cwiseProduct(dp_ + Eu);
  dzu_ = mu_.cwiseProduct(Rcu - zu_.cwiseProduct(dsu_)).cwiseQuotient(su_);
}

// Farkas: v with Aeq'v <= 0, beq'v > 0 proves {Aeq x = beq, x >= 0} empty;
// (nu, zl, zu >= 0) with C'nu + zl - zu = 0 and d'nu + l'zl - u'zu > 0 proves
// {l <= p <= u, C p = d} empty. The diverging multipliers are the candidates;
// the slack allowed in "= 0" / "<= 0" is tied to the size of the current iterate.
bool Ipm::certify_infeasible(std::string* why) {
  for (Index j = 0; j < nb_; ++j) {
    auto [b, q] = at(j);
    const VectorXd y = q.u.head(q.u.size() - b.M.rows());
    const double scale = inf_norm(y);
    if (scale == 0) continue;
    const VectorXd Atv = Aeq(b, q).transpose() * (y / scale);
    const double viol = Atv.size() ? std::max(0.0, Atv.maxCoeff()) : 0.0, bv = beq(b, q).dot(y) / scale;
    if (bv > 1e-9 * std::max(1.0, inf_norm(b.beq)) && viol * (1.0 + q.x.lpNorm<1>()) <= 1e-6 * bv) {
      *why = "block " + std::to_string(j) + ": Aeq x = beq has no solution x >= 0 (Farkas certificate)";
      return true;
    }
  }
  const double scale = std::max({inf_norm(nu_), inf_norm(zl_), inf_norm(zu_)});
  if (scale > 0) {
    VectorXd res = (zl_ - zu_) / scale;
    if (c_) res += qp_.C.transpose() * nu_ / scale;
    const double g = ((c_ ? qp_.d.dot(nu_) : 0.0) + lf_.dot(zl_) - uf_.dot(zu_)) / scale;
    if (g > 1e-9 * (1.0 + inf_norm(lf_) + inf_norm(uf_) + inf_norm(qp_.d)) &&
        inf_norm(res) * (1.0 + p_.lpNorm<1>()) <= 1e-6 * g) {
      *why = "p_lower <= p <= p_upper, C p = d has no solution (Farkas certificate)";
      return true;
    }
  }
  return false;
}

// Bound masks, finite bounds and the start p (mid-box, or 0 clamped into a
// half-infinite box); returns the data scale of the primal residual and
// counts the complementarity pairs (all, and the blocks' x_i z_i alone).
double Ipm::init_shared(Index* pairs, Index* block_pairs) {
  double scale_p = std::max(0.0, inf_norm(qp_.d));
  Index N = 0;
  for (const QpBlock& b : qp_.blocks)
    scale_p = std::max({scale_p, inf_norm(b.beq), inf_norm(b.a)}), N += b.M.cols();
  *block_pairs = N;
  const double inf = std::numeric_limits<double>::infinity();
  ml_.setZero(P_), mu_.setZero(P_), lf_.setZero(P_), uf_.setZero(P_), p_.setZero(P_);
  for (Index i = 0; i < P_; ++i) {
    const double l = qp_.p_lower[i], u = qp_.p_upper[i];
    if (l > -inf) ml_[i] = 1, lf_[i] = l, scale_p = std::max(scale_p, std::abs(l)), ++N;
    if (u < inf) mu_[i] = 1, uf_[i] = u, scale_p = std::max(scale_p, std::abs(u)), ++N;
    p_[i] = (l > -inf && u < inf) ? 0.5 * (l + u) : std::clamp(0.0, l, u);
  }
  *pairs = N;
  return scale_p + 1.0;
}

// Bound slacks at least 1% of |p| (so p may start outside a zero-width box),
// their multipliers balanced at the blocks' mean complementarity mu0.
void Ipm::start_shared_slacks(double mu0) {
  sl_.setOnes(P_), su_.setOnes(P_), zl_.setZero(P_), zu_.setZero(P_), nu_.setZero(c_);
  for (Index i = 0; i < P_; ++i) {
    const double floor = 1e-2 * std::max(1.0, std::abs(p_[i]));
    if (ml_[i]) sl_[i] = std::max(p_[i] - lf_[i], floor), zl_[i] = mu0 / sl_[i];
    if (mu_[i]) su_[i] = std::max(uf_[i] - p_[i], floor), zu_[i] = mu0 / su_[i];
  }
}

// One predictor-corrector step from the iterate the factor pass evaluated
// (shared residual Rp, its block sum f_v0, complementarity sum s0 and mean
// mu over N pairs): the shared part moves now, the blocks at the next factor pass
// (alpha_). Returns the step length.
double Ipm::newton_step(const VectorXd& Rp, const VectorXd& f_v0, double s0, double mu, Index N) {
  // Predictor (affine scaling).
  solve_shared(Rp, f_v0, -sl_.cwiseProduct(zl_), -su_.cwiseProduct(zu_), El_, Eu_, EC_);
  const Acc a = for_blocks(&Ipm::affine_block);
  save_ = false;
  if (a.threw) throw std::runtime_error("a worker failed in the predictor pass");
  const double alpha_aff = std::min(a.alpha, shared_step());
  const double s1 = a.s1 + sl_.dot(dzl_) + zl_.dot(dsl_) + su_.dot(dzu_) + zu_.dot(dsu_);
  const double s2 = a.s2 + dsl_.dot(dzl_) + dsu_.dot(dzu_);
  const double mu_aff = N ? (s0 + alpha_aff * s1 + alpha_aff * alpha_aff * s2) / static_cast<double>(N) : 0.0;
  const double sigma = mu > 0 ? std::clamp(std::pow(std::max(0.0, mu_aff) / mu, 3), 0.0, 1.0) : 0.0;
  sm_ = sigma * mu;
  // Corrector: second-order term and centering (sigma mu) in the complementarity rows.
  const VectorXd Rcl = -sl_.cwiseProduct(zl_) - dsl_.cwiseProduct(dzl_) + sm_ * ml_;
  const VectorXd Rcu = -su_.cwiseProduct(zu_) - dsu_.cwiseProduct(dzu_) + sm_ * mu_;
  solve_shared(Rp, a.v0 + sm_ * a.v1, Rcl, Rcu, El_, Eu_, EC_);
  const Acc c = for_blocks(&Ipm::corrector_block);
  if (c.threw) throw std::runtime_error("a worker failed in the corrector pass");
  // Refinement of the shared rows: their residual for the computed direction, with the
  // block corrections t_e folded in (bound and complementarity rows are exact already).
  VectorXd rp_lin = Rp - c.v1 + dzl_ - dzu_;
  VectorXd ec = EC_;
  if (c_) rp_lin += qp_.C.transpose() * dnu_, ec += qp_.C * dp_;
  const VectorXd dp0 = dp_, dnu0 = dnu_, dsl0 = dsl_, dzl0 = dzl_, dsu0 = dsu_, dzu0 = dzu_, zero = VectorXd::Zero(P_);
  solve_shared(rp_lin, c.v0, zero, zero, zero, zero, ec);
  const Acc rf = for_blocks(&Ipm::refine_block);
  if (rf.threw) throw std::runtime_error("a worker failed in the refinement pass");
  dp_ += dp0, dsl_ += dsl0, dzl_ += dzl0, dsu_ += dsu0, dzu_ += dzu0;
  if (c_) dnu_ += dnu0;
  const double alpha = std::min(1.0, kEta * std::min(rf.alpha, shared_step()));
  p_ += alpha * dp_, sl_ += alpha * dsl_, zl_ += alpha * dzl_, su_ += alpha * dsu_, zu_ += alpha * dzu_;
  if (c_) nu_ += alpha * dnu_;
  alpha_ = alpha;  // the blocks take the step at the start of the next factor pass
  return alpha;
}

// The message's presolve note, the blocks' x, p and the KKT measures.
void Ipm::finish(BlockQpResult& res, long rotated, long raised, const double kkt[3]) {
  if (raised > 0 || rotated > 0) {
    char buf[160];
    std::snprintf(buf, sizeof buf, " [presolve reduced the residual rows of %ld blocks; %ld pivots raised to their floor]",
                  rotated, raised);
    res.message += buf;
  }
  for (const BlockState& q : st_) res.x.push_back(q.x);
  res.p = p_;
  bool empty = P_ == 0;
  for (const QpBlock& b : qp_.blocks) empty = empty || b.M.cols() == 0;
  if (!empty) {
    evaluate_block_solution(qp_, res);
  } else {  // evaluate_block_solution takes maxCoeff() of empty vectors there and crashes
    res.objective = 0, res.block_residual.clear();
    for (Index j = 0; j < nb_; ++j) {
      auto [b, q] = at(j);
      res.block_residual.push_back((b.M * q.x - b.B * p_ - b.a).norm());
      res.objective += res.block_residual.back() * res.block_residual.back();
    }
    res.primal_residual = kkt[0], res.dual_residual = kkt[1], res.complementarity = kkt[2];
    res.message += " (KKT measures are the IPM's own: evaluate_block_solution cannot take P = 0 or n_j = 0)";
  }
}

BlockQpResult Ipm::run() {
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  BlockQpResult res;
  res.backend = "ipm";
  Index N = 0, Nx = 0;  // complementarity pairs: x_i z_i, then the finite bounds of p; the x_i z_i alone
  const double scale_p = init_shared(&N, &Nx);
  const double inf = std::numeric_limits<double>::infinity();
  st_.resize(static_cast<std::size_t>(nb_));
  const Acc start = for_blocks(&Ipm::start_block);
  if (start.threw) throw std::runtime_error("a worker failed in the start pass");
  if (start.bad_block >= 0) {  // no iterate to report
    res.status = QpStatus::infeasible;
    res.message = "block " + std::to_string(start.bad_block) + ": dependent rows of Aeq x = beq contradict each other";
    return res;
  }
  const double mu0 = start.s0 > 0 && Nx > 0 ? start.s0 / static_cast<double>(Nx) : 1.0;
  start_shared_slacks(mu0);
  int tiny_steps = 0;
  double kkt[3] = {0, 0, 0};  // absolute primal, relative dual, largest product at the last iterate
  double f_zero = 0;          // objectives below this count as zero in the gap test
  // The best acceptable iterate: its score, iteration, message tail and p (blocks: BlockState::xs).
  double best_score = inf;
  int best_it = -1;
  std::string best_buf;
  VectorXd best_p;
  double best_kkt[3] = {0, 0, 0};
  double progress = inf;  // largest relative KKT error, last halved at iteration progress_it
  int progress_it = 0;
  long raised = 0;  // pivots raised to their floor, all iterations
  for (int it = 0;; ++it) {
    const Acc f = for_blocks(&Ipm::factor_block);
    alpha_ = 0, save_ = false;
    if (f.threw) throw std::runtime_error("a worker failed in the factor pass");
    raised += f.raised;
    EC_ = c_ ? VectorXd(qp_.C * p_ - qp_.d) : VectorXd(0);
    El_ = ml_.cwiseProduct(p_ - sl_ - lf_);
    Eu_ = mu_.cwiseProduct(p_ + su_ - uf_);
    VectorXd Rp = -f.v1 + zl_ - zu_;
    if (c_) Rp += qp_.C.transpose() * nu_;
    const double primal = std::max({f.primal, inf_norm(EC_), inf_norm(El_), inf_norm(Eu_)}) / scale_p;
    const double dual = std::max(f.dual, inf_norm(Rp)) / (1.0 + std::max({f.dscale, inf_norm(zl_), inf_norm(zu_)}));
    const double s0 = f.s0 + sl_.dot(zl_) + su_.dot(zu_), mu = N ? s0 / static_cast<double>(N) : 0.0;
    // Objective error bound (complementarity plus what the residuals can move the objective
    // by) relative to the objective, or to kZeroObjective of the starting one when smaller.
    if (it == 0) f_zero = kZeroObjective * (f.f > 0 ? f.f : s0);
    double e = f.e + zl_.cwiseAbs().dot(El_.cwiseAbs()) + zu_.cwiseAbs().dot(Eu_.cwiseAbs()) +
               p_.cwiseAbs().dot(Rp.cwiseAbs());
    if (c_) e += nu_.cwiseAbs().dot(EC_.cwiseAbs());
    const double gap = (s0 + e) / std::max({f.f, f_zero, std::numeric_limits<double>::min()});
    const double xz_max = std::max({f.xz_max, P_ ? sl_.cwiseProduct(zl_).maxCoeff() : 0.0,
                                    P_ ? su_.cwiseProduct(zu_).maxCoeff() : 0.0});
    kkt[0] = primal * scale_p, kkt[1] = dual, kkt[2] = xz_max;
    res.iterations = it;
    char buf[200];
    std::snprintf(buf, sizeof buf, " after %d iterations (relative primal %.2e, dual %.2e, gap %.2e)", it, primal,
                  dual, gap);
    QpStatus st = QpStatus::not_run;
    std::string why;
    h_.push_back(primal);
    const bool finite = std::isfinite(primal + dual + gap + f.S.sum());
    const double score = std::max({primal, dual, gap});  // <= tolerance: optimal
    if (score < 0.5 * progress) progress = score, progress_it = it;
    if (finite && score > s_.tolerance && score <= kAcceptable * s_.tolerance && score < best_score) {
      best_score = score, best_it = it, best_buf = buf, best_p = p_, save_ = true;
      std::copy(kkt, kkt + 3, best_kkt);
    }
    if (!finite) {
      st = QpStatus::numerical_error, why = "NaN or Inf in the iterate";
    } else if (primal <= s_.tolerance && dual <= s_.tolerance && gap <= s_.tolerance) {
      st = QpStatus::optimal, why = "optimal";
    } else if (!f.ok || !factor_shared(f.S)) {
      st = QpStatus::numerical_error, why = std::string(f.ok ? "Schur complement" : "a block matrix") + " failed to factor";
    } else if (it > 10 && primal > std::max(s_.tolerance, 0.5 * h_[h_.size() - 6]) && certify_infeasible(&why)) {
      st = QpStatus::infeasible;  // only a stalled primal residual (not halved in 5 iterations) is tested
    } else if (it >= s_.max_iterations || elapsed() > s_.max_seconds) {
      st = QpStatus::iteration_limit, why = it >= s_.max_iterations ? "iteration limit" : "time limit";
    } else if (tiny_steps >= 10) {
      st = QpStatus::numerical_error, why = "no progress (step lengths < 1e-10)";
    } else if ((best_it >= 0 && it - best_it >= kStall) || it - progress_it >= kNoProgress) {
      st = QpStatus::numerical_error, why = "no progress";
    }
    if (st != QpStatus::not_run && st != QpStatus::optimal && st != QpStatus::infeasible && best_it >= 0) {
      // Back to the best acceptable iterate: optimal to kAcceptable times the tolerance.
      char acc[200];
      std::snprintf(acc, sizeof acc, "optimal to the acceptable level %g x tolerance (then %s at iteration %d)",
                    kAcceptable, why.c_str(), it);
      if (best_it != it)  // else the current iterate is the best one and xs was not written
        for (BlockState& q : st_) q.x.swap(q.xs);
      p_ = best_p, std::copy(best_kkt, best_kkt + 3, kkt);
      res.status = QpStatus::optimal, res.iterations = best_it, res.message = acc + best_buf;
      break;
    }
    if (st != QpStatus::not_run) {
      res.status = st, res.message = why + buf;
      break;
    }
    const double alpha = newton_step(Rp, f.v0, s0, mu, N);
    tiny_steps = alpha < 1e-10 ? tiny_steps + 1 : 0;
  }
  finish(res, start.rotated, raised, kkt);
  res.seconds = elapsed();
  return res;
}

}  // namespace

BlockQpResult solve_block_qp_ipm(const BlockQp& qp, const IpmSettings& settings) {
  const auto t0 = std::chrono::steady_clock::now();
  BlockQpResult res;
  res.backend = "ipm";
  std::string why;
  if (!settings.IsValid(&why) || !(why = qp.validate()).empty()) {
    res.status = QpStatus::invalid_problem, res.message = why;
    return res;
  }
  auto failed = [&](const std::string& msg) {
    res = BlockQpResult{};
    res.backend = "ipm", res.status = QpStatus::numerical_error, res.message = msg;
  };
  try {
    res = Ipm(qp, settings).run();
  } catch (const std::exception& e) {  // std::bad_alloc on a huge pool, mostly
    failed(std::string("exception: ") + e.what());
  } catch (...) {
    failed("unknown exception");
  }
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

}  // namespace eigenhand::solvers
