#include "solvers/block_qp_ipm.hpp"

#include "solvers/block_qp_ipm_kernel.hpp"

namespace eigenhand::solvers {

bool IpmSettings::IsValid(std::string* why) const {
  auto fail = [why](const char* msg) { return (why ? (*why = msg, false) : false); };
  if (max_iterations < 1) return fail("max_iterations must be >= 1");
  if (!(tolerance > 0 && tolerance < 1)) return fail("tolerance must be in (0, 1)");
  if (!(max_seconds > 0) || !std::isfinite(max_seconds)) return fail("max_seconds must be finite and > 0");
  if (threads < 1 || threads > 256) return fail("threads must be in [1, 256]");
  return true;
}

const char* to_string(KktSolve k) {
  switch (k) {
    case KktSolve::dense_schur: return "dense_schur";
    case KktSolve::sparse_cholmod: return "sparse_cholmod";
    default: return "automatic";
  }
}

namespace ipm_detail {

// The shared system's form (IpmSettings::kkt). Sparse: each block's parameter set (the nonzero
// columns of its B; rotated blocks have B' = U'B, whose zero columns stay zero), the pattern of
// the lower triangle of S (their union of products, and the whole diagonal), where each block's
// entries sit in it, and CHOLMOD's analysis of the pattern. False if that analysis fails.
bool Ipm::choose_kkt() {
  sparse_ = false;
  if (P_ == 0 || s_.kkt == KktSolve::dense_schur || (s_.kkt == KktSolve::automatic && P_ < kSparseMinParams)) return true;
  std::vector<Eigen::Triplet<double, Index>> pattern;
  for (Index i = 0; i < P_; ++i) pattern.emplace_back(i, i, 0.0);
  for (Index j = 0; j < nb_; ++j) {
    auto [b, q] = at(j);
    q.cols.clear();
    for (Index c = 0; c < P_; ++c)
      if ((b.B.col(c).array() != 0).any()) q.cols.push_back(c);
    for (std::size_t u = 0; u < q.cols.size(); ++u)
      for (std::size_t v = 0; v <= u; ++v) pattern.emplace_back(q.cols[u], q.cols[v], 0.0);
  }
  Eigen::SparseMatrix<double> S(P_, P_);
  S.setFromTriplets(pattern.begin(), pattern.end());
  S.makeCompressed();
  const double full = 0.5 * static_cast<double>(P_) * static_cast<double>(P_ + 1);
  if (s_.kkt == KktSolve::automatic && static_cast<double>(S.nonZeros()) > kSparseMaxFill * full) {
    for (BlockState& q : st_) q.cols.clear();
    return true;
  }
  auto position = [&S](Index r, Index c) {  // index of entry (r, c) in the values
    const auto* first = S.innerIndexPtr() + S.outerIndexPtr()[c];
    const auto* last = S.innerIndexPtr() + S.outerIndexPtr()[c + 1];
    return static_cast<Index>(std::lower_bound(first, last, r) - S.innerIndexPtr());
  };
  diag_pos_.resize(static_cast<std::size_t>(P_));
  for (Index i = 0; i < P_; ++i) diag_pos_[static_cast<std::size_t>(i)] = position(i, i);
  for (BlockState& q : st_) {
    q.spos.clear();
    for (std::size_t u = 0; u < q.cols.size(); ++u)
      for (std::size_t v = 0; v <= u; ++v) q.spos.push_back(position(q.cols[u], q.cols[v]));
  }
  Ssp_ = std::move(S);
  sparse_ = true;
  return Hs_.analyze(Ssp_);
}

// S's values from the blocks' W'W in block order (so independent of the thread count); returns
// their sum (a NaN or Inf check) and keeps S's diagonal.
double Ipm::assemble_sparse_schur() {
  double* val = Ssp_.valuePtr();
  std::fill(val, val + Ssp_.nonZeros(), 0.0);
  for (const BlockState& q : st_) {
    std::size_t e = 0;
    for (std::size_t u = 0; u < q.cols.size(); ++u)
      for (std::size_t v = 0; v <= u; ++v) val[q.spos[e++]] += q.Sj(static_cast<Index>(u), static_cast<Index>(v));
  }
  Sdiag_.resize(P_);
  for (Index i = 0; i < P_; ++i) Sdiag_[i] = val[diag_pos_[static_cast<std::size_t>(i)]];
  double sum = 0;
  for (Index i = 0; i < Ssp_.nonZeros(); ++i) sum += val[i];
  return sum;
}

// H = S + bound barrier terms + delta_p I, and T = C H^-1 C' + delta I for the C rows. S is a sum
// of Gram matrices, so the pivots of H are at least its barrier and delta_p terms, those of T at
// least delta: the floors only undo rounding.
bool Ipm::factor_shared(const MatrixXd& S) {
  // delta_p from S (bounded by 2 sum B'B), not from the barrier terms, which grow like 1/mu.
  VectorXd floor = ml_.cwiseProduct(zl_).cwiseQuotient(sl_) + mu_.cwiseProduct(zu_).cwiseQuotient(su_);
  floor.array() += kRegP * (1.0 + (P_ ? (sparse_ ? Sdiag_ : VectorXd(S.diagonal())).maxCoeff() : 0.0));
  if (!sparse_) {
    MatrixXd H = S;
    H.diagonal() += floor;
    if (!H_.compute(H, floor)) return false;
  } else {  // CHOLMOD has no pivot floors: H is positive definite (S is a Gram sum, floor > 0)
    Eigen::SparseMatrix<double> H = Ssp_;
    for (Index i = 0; i < P_; ++i) H.valuePtr()[diag_pos_[static_cast<std::size_t>(i)]] += floor[i];
    if (!Hs_.factor(H)) return false;
  }
  if (c_ == 0) return true;
  MatrixXd T = qp_.C * h_solve(MatrixXd(qp_.C.transpose()));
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
  dnu_ = c_ ? T_.solve(VectorXd(-EC - qp_.C * h_solve(rho))) : VectorXd(0);
  dp_ = c_ ? h_solve(VectorXd(rho + qp_.C.transpose() * dnu_)) : h_solve(rho);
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
// their multipliers balanced at the blocks' mean complementarity mu0 and raised by 1% of the
// objective's gradient in p at the start, g = sum B'w (the blocks' z get the same floor from
// their gradient M'w): a multiplier at mu0 / s alone is far below the scale of the objective,
// the barrier then hardly curves the first Newton steps in p, and where the objective is flat
// in a parameter they jump from bound to bound with short steps (26 iterations instead of 19
// on the 20,000-grasp design QP). Equal on both sides of a box, so the dual residual in p is
// that of mu0 / s alone.
void Ipm::start_shared_slacks(double mu0, const VectorXd& g) {
  sl_.setOnes(P_), su_.setOnes(P_), zl_.setZero(P_), zu_.setZero(P_), nu_.setZero(c_);
  const double zg = kStartShift * inf_norm(g);
  for (Index i = 0; i < P_; ++i) {
    const double floor = 1e-2 * std::max(1.0, std::abs(p_[i]));
    if (ml_[i]) sl_[i] = std::max(p_[i] - lf_[i], floor), zl_[i] = mu0 / sl_[i] + zg;
    if (mu_[i]) su_[i] = std::max(uf_[i] - p_[i], floor), zu_[i] = mu0 / su_[i] + zg;
  }
}

// One predictor-corrector step from the iterate the factor pass evaluated
// (shared residual Rp, its block sum f_v0, complementarity sum s0 and mean
// mu over N pairs, the blocks' largest primal residual primal): the shared part moves now, the
// blocks at the next factor pass (alpha_). Returns the step length.
double Ipm::newton_step(const VectorXd& Rp, const VectorXd& f_v0, double s0, double mu, Index N, double primal) {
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
  // Only where the direction's error in the linearized rows (the blocks' primal rows, the shared
  // dual and C rows) exceeds kRefine of the residual it is to remove: elsewhere the refined step
  // would change the next residual by less than that fraction (in the early iterations the
  // error is ~1e-15 against residuals ~1e-3; at the end D^-1 ~ 1e12 makes it ~1e-12 against ~0).
  if (!s_.refine_every_step && c.primal <= kRefine * primal && inf_norm(rp_lin) <= kRefine * inf_norm(Rp) &&
      inf_norm(ec) <= kRefine * inf_norm(EC_))
    return take_step(c.alpha);
  const VectorXd dp0 = dp_, dnu0 = dnu_, dsl0 = dsl_, dzl0 = dzl_, dsu0 = dsu_, dzu0 = dzu_, zero = VectorXd::Zero(P_);
  solve_shared(rp_lin, c.v0, zero, zero, zero, zero, ec);
  const Acc rf = for_blocks(&Ipm::refine_block);
  if (rf.threw) throw std::runtime_error("a worker failed in the refinement pass");
  dp_ += dp0, dsl_ += dsl0, dzl_ += dzl0, dsu_ += dsu0, dzu_ += dzu0;
  if (c_) dnu_ += dnu0;
  return take_step(rf.alpha);
}

// The step along the direction, alpha_blocks the blocks' largest step to their boundary.
double Ipm::take_step(double alpha_blocks) {
  const double alpha = std::min(1.0, kEta * std::min(alpha_blocks, shared_step()));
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
  const bool kkt_ok = choose_kkt();
  res.kkt = sparse_ ? "sparse_cholmod" : "dense_schur";
  if (!kkt_ok) {
    res.status = QpStatus::numerical_error;
    res.message = "CHOLMOD could not analyse the pattern of the Schur complement";
    return res;
  }
  const Acc start = for_blocks(&Ipm::start_block);
  if (start.threw) throw std::runtime_error("a worker failed in the start pass");
  if (start.bad_block >= 0) {  // no iterate to report
    res.status = QpStatus::infeasible;
    res.message = "block " + std::to_string(start.bad_block) + ": dependent rows of Aeq x = beq contradict each other";
    return res;
  }
  const double mu0 = start.s0 > 0 && Nx > 0 ? start.s0 / static_cast<double>(Nx) : 1.0;
  start_shared_slacks(mu0, start.v1);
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
    const double schur_sum = sparse_ ? assemble_sparse_schur() : f.S.sum();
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
    const bool finite = std::isfinite(primal + dual + gap + schur_sum);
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
    const double alpha = newton_step(Rp, f.v0, s0, mu, N, f.primal);
    tiny_steps = alpha < 1e-10 ? tiny_steps + 1 : 0;
  }
  finish(res, start.rotated, raised, kkt);
  res.seconds = elapsed();
  return res;
}

}  // namespace ipm_detail

using ipm_detail::Ipm;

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
