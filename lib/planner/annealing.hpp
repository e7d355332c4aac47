// Simulated annealing after Ingber (1989), as the thesis uses it (§4.2,
// Algorithm 1; §5.5; appendix A), generic over a bounded state vector and an
// energy callback (lower is better; the planner's energy is -Q).
//
// Neighbours (A.1): each variable i of the current state x moves by
//     x_i' = x_i + y (upper_i - lower_i),   y = sgn(u) T [(1 + 1/T)^|u| - 1],
// with the generating variable u ~ U[-1, 1] and the generating temperature T;
// y lies in [-1, 1], and small jumps grow more likely as T falls (A.2). A
// draw that leaves [lower_i, upper_i] is redrawn (Ingber), at most
// `max_bound_draws` times, then clamped to the bound (counted).
//
// Biased neighbours (§5.5, (5.5)-(5.6), appendix A): a variable may carry an
// operator target x_t with a confidence sigma in [0, 1]. The target jump
// (x_t - x_i)/(upper_i - lower_i) gives u_t = y^-1(target jump), and u is
// drawn from a normal of mean u_t and variance 1 - sigma instead (Box-Muller),
// truncated to u's domain [-1, 1] by redrawing (at most `max_bias_draws`
// times, then a uniform u, counted). The density of y is then (A.3) up to the
// truncation's normalization (biased_jump_pdf). With sigma = 1 the jump lands
// on the target exactly (x_i' = x_t).
//
// Schedule (Ingber's "very fast" annealing): at iteration k (from 1),
//     T(k) = T_0 exp(-c k^(1/D)),   D = the number of variables,
// for the generating temperature and, with its own T_0 and c, for the
// acceptance temperature; each c is set so that T reaches the given final
// value at the last iteration (or at the restart period). Acceptance
// (Metropolis): a state of lower or equal energy is always taken, a worse one
// with probability exp(-(E' - E)/T_acc). (The thesis' Algorithm 1 writes
// "ProbabilityJump > 0.5"; with a uniform draw in its place this is the
// standard rule Ingber uses.)
//
// Illegal states (the energy callback returns nothing: collision, joint
// limits) are redrawn, at most `max_illegal_draws` times per iteration; an
// iteration that finds no legal neighbour keeps the current state and counts
// as stuck, so a run always ends after `iterations` iterations. The random
// start tries at most `max_start_draws` uniform states.
//
// A neighbour's energy is needed only where it can change the run: to be
// offered to the best list (below its threshold) or to be accepted. With a
// lower bound L of it from the problem (bounded_energy) and L above the
// current energy, the Metropolis draw u is certain to be made and is made
// first; if L is not below the best list's threshold and u >= exp(-(L -
// E)/T_acc) (times 1 + 1e-12, over exp's rounding), the neighbour is
// rejected whatever its energy, and it is not computed. The run (states,
// energies, random draws, best list) is the same as without the bound.
//
// Reproducible: one std::mt19937_64 seeded from `seed`, with our own
// uniform and normal transforms (random.hpp), so a seed gives the same run
// on any platform.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "lib/planner/random.hpp"

namespace eigenhand::planner {

// (A.1) for u in [-1, 1], T > 0: y in [-1, 1].
double ingber_jump(double u, double temperature);
// Its inverse: the u in [-1, 1] with ingber_jump(u, T) = y, y in [-1, 1].
double ingber_jump_inverse(double y, double temperature);
// (A.2): density of y when u ~ U[-1, 1].
double ingber_jump_pdf(double y, double temperature);
// (A.3): density of y when u ~ N(u_t, 1 - sigma) truncated to [-1, 1]:
//     n(y^-1(x)) / Z * |d y^-1 / dx| = n(y^-1(x)) / Z * 2 PDF_y(x),
// Z = P(-1 <= u <= 1). (The thesis writes n(y^-1(x)) PDF_y(x): the same shape,
// without the constant 2/Z that makes it integrate to one.) sigma < 1.
double biased_jump_pdf(double y, double temperature, double u_target, double sigma);

struct Target {
  double value = 0.0;       // x_t, inside the variable's bounds
  double confidence = 0.0;  // sigma in [0, 1]
};

struct JumpDraw {
  double y = 0.0;
  bool fallback = false;  // biased: no u in [-1, 1] within the draws, a uniform u was used
  bool exact = false;     // sigma = 1: the jump is the target jump itself
};
// One jump y at temperature T: unbiased (target_jump absent) or biased toward
// `target_jump` in [-1, 1] with confidence sigma.
JumpDraw draw_jump(Random& rng, double temperature, std::optional<double> target_jump, double sigma, int max_bias_draws);

struct AnnealSettings {
  long iterations = 70000;  // the thesis' (§4.2)
  std::uint64_t seed = 1;
  double generating_t0 = 1.0;  // T of (A.1): jumps in units of each variable's range
  double generating_final = 1e-4;
  double acceptance_t0 = 1.0;  // in energy units
  double acceptance_final = 1e-4;
  int schedule_dimension = 0;  // D in k^(1/D); 0: the number of variables
  long restart_every = 0;      // reset the temperatures every this many iterations (thesis §5.3.3: 2000); 0: never
  int best_count = 20;         // the thesis' best list
  int max_illegal_draws = 100;   // neighbours tried per iteration before it counts as stuck
  int max_start_draws = 10000;   // uniform states tried for the start
  int max_bound_draws = 20;      // redraws of a jump that leaves the bounds, then clamp
  int max_bias_draws = 64;       // redraws of a biased u outside [-1, 1], then uniform
  long trace_every = 0;          // record the run every this many iterations (0: none)
  bool IsValid(std::string* why) const;
};

// A legal state's energy, or a lower bound of it (exact = false).
struct EnergyValue {
  double value = 0.0;
  bool exact = true;
};

struct AnnealProblem {
  Eigen::VectorXd lower, upper;  // bounds of each variable (lower == upper: fixed)
  // Energy of a legal state; std::nullopt marks an illegal one.
  std::function<std::optional<double>(const Eigen::VectorXd&)> energy;
  // Optional, the same energy with a shortcut, for the iterations (the start
  // uses `energy`): for a legal state the callback finds a lower bound L of
  // the energy (L <= the value `energy` returns) and calls needed(L) once;
  // when that is false it may return L (exact = false) instead of the
  // energy. std::nullopt for an illegal state (needed not called).
  std::function<std::optional<EnergyValue>(const Eigen::VectorXd&, const std::function<bool(double)>& needed)>
      bounded_energy;
  // Whether two states count as different solutions in the best list
  // (default: any difference at all).
  std::function<bool(const Eigen::VectorXd&, const Eigen::VectorXd&)> distinct;
  std::optional<Eigen::VectorXd> start;  // a start state (else uniform random); must be legal
};

struct BestState {
  Eigen::VectorXd x;
  double energy = 0.0;
  long iteration = 0;  // when it was found (0: the start)
};

// The best distinct states seen, ascending energy. A state enters if it beats
// every listed state it is not distinct from (those leave) and the list has
// room or it beats the worst; the list stays pairwise distinct.
class BestList {
 public:
  BestList(int capacity, std::function<bool(const Eigen::VectorXd&, const Eigen::VectorXd&)> distinct);
  bool offer(const Eigen::VectorXd& x, double energy, long iteration);
  const std::vector<BestState>& states() const { return states_; }
  // Energy a new state must beat to have a chance (+inf while not full).
  double threshold() const;

 private:
  int capacity_;
  std::function<bool(const Eigen::VectorXd&, const Eigen::VectorXd&)> distinct_;
  std::vector<BestState> states_;
};

enum class AnnealStatus { finished, no_legal_start };
const char* to_string(AnnealStatus s);

struct AnnealTracePoint {
  long iteration = 0;
  double best_energy = 0.0, current_energy = 0.0;
  double generating_temperature = 0.0, acceptance_temperature = 0.0;
};

struct AnnealCounters {
  long iterations = 0;        // completed
  long evaluations = 0;       // energy callbacks (legal and illegal)
  long illegal = 0;           // states the callback refused (start draws included)
  long stuck = 0;             // iterations without a legal neighbour in max_illegal_draws
  long accepted = 0;          // moves to the neighbour
  long start_draws = 0;       // uniform states tried for the start
  long bound_clamps = 0;      // jumps clamped after max_bound_draws
  long bias_fallbacks = 0;    // biased draws that fell back to a uniform u
  long bound_rejections = 0;  // neighbours rejected on a lower bound of their energy (bounded_energy)
};

struct AnnealResult {
  AnnealStatus status = AnnealStatus::finished;
  std::string message;
  std::vector<BestState> best;  // ascending energy, pairwise distinct
  Eigen::VectorXd current;      // the final current state
  double current_energy = 0.0;
  AnnealCounters counters;
  std::vector<AnnealTracePoint> trace;
};

// The annealer as a state machine: the interactive planner changes targets
// and restarts between steps; run() does the whole schedule.
class Annealer {
 public:
  Annealer(AnnealProblem problem, AnnealSettings settings);  // std::invalid_argument on bad settings or bounds

  // Finds the start state; false (status no_legal_start) if none was legal.
  bool start();
  // One iteration (start() first). Returns false once `iterations` are done.
  bool step();
  AnnealResult run();  // start() and every step; the result

  void set_target(int variable, Target t);  // std::invalid_argument outside the bounds or sigma outside [0, 1]
  void clear_target(int variable);
  void restart();  // temperatures back to T_0 (the iteration count goes on)

  double generating_temperature() const;  // at the next iteration
  double acceptance_temperature() const;
  const BestList& best() const { return best_; }
  const Eigen::VectorXd& current() const { return x_; }
  double current_energy() const { return e_; }
  const AnnealCounters& counters() const { return counters_; }
  AnnealResult result() const;

  // The neighbour of x at the next iteration's temperature (no evaluation).
  Eigen::VectorXd neighbour(const Eigen::VectorXd& x);

 private:
  double temperature(double t0, double c) const;
  std::optional<double> evaluate(const Eigen::VectorXd& x);
  std::optional<EnergyValue> evaluate(const Eigen::VectorXd& x, const std::function<bool(double)>& needed);

  AnnealProblem p_;
  AnnealSettings s_;
  Random rng_;
  BestList best_;
  std::vector<std::optional<Target>> targets_;
  Eigen::VectorXd x_;
  double e_ = 0.0;
  double c_gen_ = 0.0, c_acc_ = 0.0, inv_dim_ = 1.0;
  long k_ = 0, k_schedule_ = 0;  // iterations done; iterations since the last restart
  bool started_ = false, no_start_ = false;
  AnnealCounters counters_;
  std::vector<AnnealTracePoint> trace_;
};

}  // namespace eigenhand::planner
