// The per-block steps of the interior-point method (solvers/block_qp_ipm_kernel.hpp):
// presolve and start, factorization, back substitution, predictor, corrector and
// refinement of one block.
#include "solvers/block_qp_ipm_kernel.hpp"

namespace eigenhand::solvers::ipm_detail {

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
  MatrixXd Mr;  // the nonzero residual rows when rotated
  if (mscale > 0) {
    MatrixXd Mp = b.M;
    if (e > 0) Mp.noalias() -= (b.M * Q) * Q.transpose();
    const Eigen::ColPivHouseholderQR<MatrixXd> qm(Mp);
    Index kr = 0;
    for (Index i = 0; i < std::min(m, n); ++i) kr += std::abs(qm.matrixQR()(i, i)) > kRank * mscale;
    if (kr < m) {
      const MatrixXd Ut = qm.householderQ().transpose();
      q.rotated = true, ++a.rotated;
      Mr.noalias() = Ut.topRows(kr) * Mp;  // the rows below are zero
      q.Br.noalias() = Ut * b.B;
      q.ar.noalias() = Ut * (b.a - b.M * x);
    }
  }
  // Residual r = M x - B p - a and the gradient M'w of the rows as the IPM sees them.
  auto residual = [&, &b = b, &q = q](const VectorXd& v) {  // init-captures: clang 14 cannot capture structured bindings
    VectorXd r = -(Bj(b, q) * p_ + aj(b, q));
    if (q.rotated) r.head(Mr.rows()) += Mr * v;
    else r += b.M * v;
    return r;
  };
  const VectorXd w = -2.0 * residual(x);
  const VectorXd Mw = q.rotated ? VectorXd(Mr.transpose() * w.head(Mr.rows())) : VectorXd(b.M.transpose() * w);
  q.G.setZero(e + m, n);
  q.G.topRows(e) = A;
  if (q.rotated) q.G.middleRows(e, Mr.rows()) = Mr;
  else q.G.bottomRows(m) = b.M;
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
  if (P_ > 0) a.v1.noalias() += Bj(b, q).transpose() * q.u.tail(m);
}

// Pass 1: take the last step, evaluate residuals, factor K_j, add the Schur
// contribution and the affine right-hand side B' (K^-1 rho)_w.
void Ipm::factor_block(Index j, Acc& a, Scratch& s) {
  auto [b, q] = at(j);
  const Index m = b.M.rows(), e = q.u.size() - m, k = e + m;
  if (alpha_ > 0) q.x += alpha_ * q.dx, q.z += alpha_ * q.dz, q.u += alpha_ * q.du, q.r += alpha_ * q.dr;
  q.Rx.noalias() = q.G.transpose() * q.u, q.Rx += q.z;
  prepare(q, s);
  q.Rr = -q.u.tail(m) - 2.0 * q.r;
  q.rho.noalias() = -(q.G * q.x);
  q.rho.head(e) += beq(b, q);
  q.rho.tail(m) += aj(b, q) + q.r;
  q.rho.tail(m).noalias() += Bj(b, q) * p_;
  a.primal = std::max(a.primal, inf_norm(q.rho));
  a.dual = std::max({a.dual, inf_norm(q.Rx), inf_norm(q.Rr)});
  a.dscale = std::max({a.dscale, inf_norm(q.u.tail(m)), inf_norm(q.z)});
  // What the residuals can move the objective by (see the stopping test in the header).
  a.e += q.u.cwiseAbs().dot(q.rho.cwiseAbs()) + q.x.cwiseAbs().dot(q.Rx.cwiseAbs()) + q.r.cwiseAbs().dot(q.Rr.cwiseAbs());
  q.rho.tail(m) += 0.5 * q.Rr;
  a.s0 += q.x.dot(q.z), a.f += q.r.squaredNorm();
  a.xz_max = std::max(a.xz_max, q.x.size() ? q.x.cwiseProduct(q.z).maxCoeff() : 0.0);
  a.v1.noalias() += Bj(b, q).transpose() * q.u.tail(m);
  gram_lower(q.G, s.dinv, s.K, s.v);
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
  // W = L^-1 [0; B]: its first e rows are zero, so only the last m are formed, and the Schur
  // contributions W'W are summed on the lower triangle (all that the shared Cholesky reads).
  if (P_ > 0 && !sparse_) {  // no shared parameters: no Schur term (and no block of an empty matrix)
    s.W = Bj(b, q);
    q.K.solve_trailing_l_in_place(s.W);
    add_gram_lower(s.W, a.S);
  } else if (P_ > 0) {  // sparse: W'W over the block's own parameters, summed in block order later
    s.W = Bj(b, q)(Eigen::all, q.cols);
    q.K.solve_trailing_l_in_place(s.W);
    q.Sj.setZero(s.W.cols(), s.W.cols());
    add_gram_lower(s.W, q.Sj);
  }
  // Affine scaling: complementarity right-hand side -x z, so h = Rx + (-x z) / x = Rx - z.
  s.h = q.Rx - q.z;
  q.t_aff = q.rho;
  s.v = s.dinv.cwiseProduct(s.h);  // (operands of products evaluated into scratch: no heap temporaries)
  q.t_aff.noalias() -= q.G * s.v;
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
  q.dx.noalias() = q.G.transpose() * q.du;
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
  prepare(q, s);
  s.Rc = -q.x.cwiseProduct(q.z);
  s.h = q.Rx - q.z;
  back_substitute(b, q, s, q.t_aff, dp_);
  a.alpha = std::min({a.alpha, max_step(q.x, q.dx), max_step(q.z, q.dz)});
  a.s0 += q.x.dot(q.z), a.s1 += q.x.dot(q.dz) + q.z.dot(q.dx), a.s2 += q.dx.dot(q.dz);
  s.Rc -= q.dx.cwiseProduct(q.dz);
  s.h = q.Rx + s.Rc.cwiseQuotient(q.x);
  q.t0 = q.rho;
  s.v = s.dinv.cwiseProduct(s.h);
  q.t0.noalias() -= q.G * s.v;
  q.K.solve_in_place(q.t0);
  a.v0.noalias() += Bj(b, q).transpose() * q.t0.tail(m);
  s.v = s.dinv.cwiseQuotient(q.x);
  q.t1.noalias() = -(q.G * s.v);
  q.K.solve_in_place(q.t1);
  a.v1.noalias() += Bj(b, q).transpose() * q.t1.tail(m);
}

// Pass 3: the combined predictor-corrector direction. Near the end D^-1 spans
// ~1e+-12 and the rounding in dx = D^-1 (G' du + h) leaves the linearized
// primal rows G dx - (0; B dp + dr) = -(residual) off by ~1e-10, which would
// stall primal feasibility there. So the pass also starts one step of
// iterative refinement of the whole Newton system: the block's primal row
// error e, t_e = K^-1 (-e) (in t_aff, no longer needed) and the sums
// B' t_e and B' dw for the shared row; it also gives the largest error e and the step length of
// the unrefined direction (taken where the refinement would not matter, see newton_step).
void Ipm::corrector_block(Index j, Acc& a, Scratch& s) {
  auto [b, q] = at(j);
  const Index m = b.M.rows();
  prepare(q, s);
  s.Rc = -q.x.cwiseProduct(q.z) - q.dx.cwiseProduct(q.dz);
  s.Rc.array() += sm_;
  s.h = q.Rx + s.Rc.cwiseQuotient(q.x);
  s.t = q.t0 + sm_ * q.t1;
  back_substitute(b, q, s, s.t, dp_);
  a.alpha = std::min({a.alpha, max_step(q.x, q.dx), max_step(q.z, q.dz)});  // taken if not refined
  q.t_aff.noalias() = q.rho - q.G * q.dx;
  q.t_aff.tail(m) += q.dr - 0.5 * q.Rr;
  q.t_aff.tail(m).noalias() += Bj(b, q) * dp_;
  a.primal = std::max(a.primal, inf_norm(q.t_aff));
  q.K.solve_in_place(q.t_aff);
  a.v0.noalias() += Bj(b, q).transpose() * q.t_aff.tail(m);
  a.v1.noalias() += Bj(b, q).transpose() * q.du.tail(m);
}

// Pass 4: the refinement for the shared correction dp (dual rows kept:
// ddx = D^-1 G' ddu, ddz = -D ddx, ddr = -ddw / 2), and the step length.
void Ipm::refine_block(Index j, Acc& a, Scratch& s) {
  auto [b, q] = at(j);
  const Index m = b.M.rows();
  prepare(q, s);
  s.t.setZero(q.u.size());
  s.t.tail(m).noalias() = Bj(b, q) * dp_;
  q.K.solve_in_place(s.t);
  s.t += q.t_aff;
  s.h.noalias() = q.G.transpose() * s.t;  // products kept out of coefficient-wise expressions: no temporaries
  s.h = s.dinv.cwiseProduct(s.h);
  q.dx += s.h, q.dz -= q.z.cwiseProduct(s.h).cwiseQuotient(q.x), q.du += s.t, q.dr -= 0.5 * s.t.tail(m);
  a.alpha = std::min({a.alpha, max_step(q.x, q.dx), max_step(q.z, q.dz)});
}

}  // namespace eigenhand::solvers::ipm_detail
