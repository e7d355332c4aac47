#include "lib/planner/annealing.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace eigenhand::planner {

double ingber_jump(double u, double t) {
  const double a = std::abs(u);
  const double y = t * std::expm1(a * std::log1p(1.0 / t));
  return u < 0 ? -y : (u > 0 ? y : 0.0);
}

double ingber_jump_inverse(double y, double t) {
  const double a = std::log1p(std::abs(y) / t) / std::log1p(1.0 / t);
  return y < 0 ? -a : (y > 0 ? a : 0.0);
}

double ingber_jump_pdf(double y, double t) { return 1.0 / (2.0 * (std::abs(y) + t) * std::log1p(1.0 / t)); }

namespace {

double normal_cdf(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }

}  // namespace

double biased_jump_pdf(double y, double t, double u_target, double sigma) {
  const double var = 1.0 - sigma;
  const double sd = std::sqrt(var);
  const double u = ingber_jump_inverse(y, t);
  const double n = std::exp(-0.5 * (u - u_target) * (u - u_target) / var) / std::sqrt(2.0 * M_PI * var);
  const double z = normal_cdf((1.0 - u_target) / sd) - normal_cdf((-1.0 - u_target) / sd);
  return n / z * 2.0 * ingber_jump_pdf(y, t);
}

JumpDraw draw_jump(Random& rng, double t, std::optional<double> target_jump, double sigma, int max_bias_draws) {
  JumpDraw d;
  if (!target_jump) {
    d.y = ingber_jump(rng.uniform(-1.0, 1.0), t);
    return d;
  }
  if (sigma >= 1.0) {  // variance 0: u = u_t, y = y(u_t) = the target jump
    d.y = *target_jump;
    d.exact = true;
    return d;
  }
  const double ut = ingber_jump_inverse(std::clamp(*target_jump, -1.0, 1.0), t);
  const double sd = std::sqrt(1.0 - sigma);
  for (int i = 0; i < max_bias_draws; ++i) {
    const double u = ut + sd * rng.normal();
    if (u >= -1.0 && u <= 1.0) {
      d.y = ingber_jump(u, t);
      return d;
    }
  }
  d.fallback = true;
  d.y = ingber_jump(rng.uniform(-1.0, 1.0), t);
  return d;
}

bool AnnealSettings::IsValid(std::string* why) const {
  auto bad = [&](const char* w) {
    if (why) *why = w;
    return false;
  };
  if (iterations < 0) return bad("iterations must be >= 0");
  if (!(generating_t0 > 0) || !(generating_final > 0) || generating_final > generating_t0)
    return bad("generating temperatures: need 0 < final <= t0");
  if (!(acceptance_t0 > 0) || !(acceptance_final > 0) || acceptance_final > acceptance_t0)
    return bad("acceptance temperatures: need 0 < final <= t0");
  if (schedule_dimension < 0) return bad("schedule_dimension must be >= 0");
  if (restart_every < 0) return bad("restart_every must be >= 0");
  if (best_count < 1) return bad("best_count must be >= 1");
  if (max_illegal_draws < 1 || max_start_draws < 1 || max_bound_draws < 1 || max_bias_draws < 1)
    return bad("the draw limits must be >= 1");
  if (trace_every < 0) return bad("trace_every must be >= 0");
  return true;
}

BestList::BestList(int capacity, std::function<bool(const Eigen::VectorXd&, const Eigen::VectorXd&)> distinct)
    : capacity_(capacity), distinct_(std::move(distinct)) {
  if (!distinct_)
    distinct_ = [](const Eigen::VectorXd& a, const Eigen::VectorXd& b) { return (a.array() != b.array()).any(); };
}

double BestList::threshold() const {
  return static_cast<int>(states_.size()) < capacity_ ? std::numeric_limits<double>::infinity() : states_.back().energy;
}

bool BestList::offer(const Eigen::VectorXd& x, double energy, long iteration) {
  if (!(energy < threshold())) return false;
  std::vector<std::size_t> similar;
  for (std::size_t i = 0; i < states_.size(); ++i) {
    if (distinct_(states_[i].x, x)) continue;
    if (states_[i].energy <= energy) return false;  // a better representative is listed
    similar.push_back(i);
  }
  for (auto it = similar.rbegin(); it != similar.rend(); ++it) states_.erase(states_.begin() + static_cast<long>(*it));
  const auto at = std::upper_bound(states_.begin(), states_.end(), energy,
                                   [](double e, const BestState& s) { return e < s.energy; });
  states_.insert(at, BestState{x, energy, iteration});
  if (static_cast<int>(states_.size()) > capacity_) states_.pop_back();
  return true;
}

const char* to_string(AnnealStatus s) {
  switch (s) {
    case AnnealStatus::finished: return "finished";
    case AnnealStatus::no_legal_start: return "no_legal_start";
  }
  return "?";
}

Annealer::Annealer(AnnealProblem problem, AnnealSettings settings)
    : p_(std::move(problem)), s_(settings), rng_(settings.seed), best_(settings.best_count, p_.distinct) {
  std::string why;
  if (!s_.IsValid(&why)) throw std::invalid_argument("annealing settings: " + why);
  const Eigen::Index n = p_.lower.size();
  if (n < 1 || p_.upper.size() != n) throw std::invalid_argument("annealing: lower and upper bounds of the same size >= 1");
  for (Eigen::Index i = 0; i < n; ++i)
    if (!std::isfinite(p_.lower[i]) || !std::isfinite(p_.upper[i]) || p_.lower[i] > p_.upper[i])
      throw std::invalid_argument("annealing: bounds must be finite with lower <= upper (variable " + std::to_string(i) + ")");
  if (!p_.energy) throw std::invalid_argument("annealing: no energy callback");
  if (p_.start && p_.start->size() != n) throw std::invalid_argument("annealing: start state of the wrong size");
  targets_.assign(static_cast<std::size_t>(n), std::nullopt);
  const double dim = s_.schedule_dimension > 0 ? s_.schedule_dimension : static_cast<double>(n);
  inv_dim_ = 1.0 / dim;
  const double horizon = static_cast<double>(std::max<long>(1, s_.restart_every > 0 ? s_.restart_every : s_.iterations));
  const double kd = std::pow(horizon, inv_dim_);
  c_gen_ = std::log(s_.generating_t0 / s_.generating_final) / kd;
  c_acc_ = std::log(s_.acceptance_t0 / s_.acceptance_final) / kd;
}

double Annealer::temperature(double t0, double c) const {
  long k = k_schedule_ + 1;
  if (s_.restart_every > 0 && k > s_.restart_every) k = 1;
  return t0 * std::exp(-c * std::pow(static_cast<double>(k), inv_dim_));
}

double Annealer::generating_temperature() const { return temperature(s_.generating_t0, c_gen_); }
double Annealer::acceptance_temperature() const { return temperature(s_.acceptance_t0, c_acc_); }

void Annealer::set_target(int i, Target t) {
  if (i < 0 || i >= static_cast<int>(targets_.size())) throw std::invalid_argument("annealing: no such variable");
  if (!(t.value >= p_.lower[i] && t.value <= p_.upper[i]))
    throw std::invalid_argument("annealing: target outside the variable's bounds");
  if (!(t.confidence >= 0.0 && t.confidence <= 1.0)) throw std::invalid_argument("annealing: confidence outside [0, 1]");
  targets_[static_cast<std::size_t>(i)] = t;
}

void Annealer::clear_target(int i) {
  if (i < 0 || i >= static_cast<int>(targets_.size())) throw std::invalid_argument("annealing: no such variable");
  targets_[static_cast<std::size_t>(i)].reset();
}

void Annealer::restart() { k_schedule_ = 0; }

std::optional<double> Annealer::evaluate(const Eigen::VectorXd& x) {
  ++counters_.evaluations;
  const std::optional<double> e = p_.energy(x);
  if (!e) {
    ++counters_.illegal;
    return std::nullopt;
  }
  if (std::isnan(*e)) throw std::runtime_error("annealing: the energy callback returned NaN");
  return e;
}

std::optional<EnergyValue> Annealer::evaluate(const Eigen::VectorXd& x, const std::function<bool(double)>& needed) {
  ++counters_.evaluations;
  const std::optional<EnergyValue> e = p_.bounded_energy(x, needed);
  if (!e) {
    ++counters_.illegal;
    return std::nullopt;
  }
  if (std::isnan(e->value)) throw std::runtime_error("annealing: the energy callback returned NaN");
  return e;
}

Eigen::VectorXd Annealer::neighbour(const Eigen::VectorXd& x) {
  const double t = generating_temperature();
  Eigen::VectorXd out = x;
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const double lo = p_.lower[i], hi = p_.upper[i], range = hi - lo;
    if (!(range > 0)) continue;
    const auto& target = targets_[static_cast<std::size_t>(i)];
    std::optional<double> tj;
    double sigma = 0.0;
    if (target) {
      tj = (target->value - x[i]) / range;  // (5.5)
      sigma = target->confidence;
    }
    double v = x[i];
    bool inside = false;
    for (int d = 0; d < s_.max_bound_draws && !inside; ++d) {
      const JumpDraw j = draw_jump(rng_, t, tj, sigma, s_.max_bias_draws);
      if (j.fallback) ++counters_.bias_fallbacks;
      v = j.exact ? target->value : x[i] + j.y * range;  // (5.4); sigma = 1 lands on x_t itself
      inside = v >= lo && v <= hi;
    }
    if (!inside) {
      v = std::clamp(v, lo, hi);
      ++counters_.bound_clamps;
    }
    out[i] = v;
  }
  return out;
}

bool Annealer::start() {
  started_ = true;
  no_start_ = false;
  if (p_.start) {
    const Eigen::VectorXd& x = *p_.start;
    for (Eigen::Index i = 0; i < x.size(); ++i)
      if (!(x[i] >= p_.lower[i] && x[i] <= p_.upper[i])) throw std::invalid_argument("annealing: start state outside the bounds");
    ++counters_.start_draws;
    if (const auto e = evaluate(x)) {
      x_ = x;
      e_ = *e;
      best_.offer(x_, e_, 0);
      return true;
    }
    no_start_ = true;
    return false;
  }
  Eigen::VectorXd x(p_.lower.size());
  for (int a = 0; a < s_.max_start_draws; ++a) {
    for (Eigen::Index i = 0; i < x.size(); ++i) x[i] = rng_.uniform(p_.lower[i], p_.upper[i]);
    ++counters_.start_draws;
    if (const auto e = evaluate(x)) {
      x_ = x;
      e_ = *e;
      best_.offer(x_, e_, 0);
      return true;
    }
  }
  no_start_ = true;
  return false;
}

bool Annealer::step() {
  if (!started_ || no_start_ || counters_.iterations >= s_.iterations) return false;
  const double t_acc = acceptance_temperature();
  const double t_gen = generating_temperature();
  std::optional<double> e;
  bool exact = true;
  std::optional<double> draw;  // the Metropolis draw, when made before the energy
  const double threshold = best_.threshold();
  // Whether a neighbour whose energy is at least `bound` needs its energy.
  const auto needed = [&](double bound) {
    if (!(bound > e_) || !(bound >= threshold)) return true;
    draw = rng_.uniform();  // energy > e_: the draw below is certain
    return *draw < std::exp(-(bound - e_) / t_acc) * (1.0 + 1e-12);
  };
  Eigen::VectorXd y;
  for (int a = 0; a < s_.max_illegal_draws && !e; ++a) {
    y = neighbour(x_);
    if (p_.bounded_energy) {
      if (const std::optional<EnergyValue> v = evaluate(y, needed)) {
        e = v->value;
        exact = v->exact;
      }
    } else {
      e = evaluate(y);
    }
  }
  ++k_;
  ++k_schedule_;
  if (s_.restart_every > 0 && k_schedule_ > s_.restart_every) k_schedule_ = 1;
  ++counters_.iterations;
  if (!e) {
    ++counters_.stuck;
  } else if (!exact) {
    ++counters_.bound_rejections;
  } else {
    best_.offer(y, *e, k_);
    if (*e <= e_ || (draw ? *draw : rng_.uniform()) < std::exp(-(*e - e_) / t_acc)) {
      x_ = y;
      e_ = *e;
      ++counters_.accepted;
    }
  }
  if (s_.trace_every > 0 && (k_ % s_.trace_every == 0 || counters_.iterations == s_.iterations))
    trace_.push_back(AnnealTracePoint{k_, best_.states().empty() ? e_ : best_.states().front().energy, e_, t_gen, t_acc});
  return counters_.iterations < s_.iterations;
}

AnnealResult Annealer::result() const {
  AnnealResult r;
  r.status = no_start_ ? AnnealStatus::no_legal_start : AnnealStatus::finished;
  if (no_start_)
    r.message = p_.start ? "the given start state is illegal"
                         : "no legal state among " + std::to_string(counters_.start_draws) + " uniform draws";
  r.best = best_.states();
  r.current = x_;
  r.current_energy = e_;
  r.counters = counters_;
  r.trace = trace_;
  return r;
}

AnnealResult Annealer::run() {
  if (!started_) start();
  while (step()) {
  }
  return result();
}

}  // namespace eigenhand::planner
