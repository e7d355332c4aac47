// The free joints' posture at an actuation level (lib/sim/closing.hpp,
// free_equilibrium): Newton's method on the tendon-spring torque balance of
// the joints that are neither stopped nor on a limit, with limits taken and
// released as the torques press against them or let go.
#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "lib/model/kinematics.hpp"
#include "lib/model/tendon.hpp"
#include "lib/sim/closing.hpp"

namespace eigenhand::sim {
namespace {

void actuator_forces(const model::HandModel &m, double s, Eigen::VectorXd &f) {
  f.resize(static_cast<Eigen::Index>(m.actuators.size()));
  for (std::size_t a = 0; a < m.actuators.size(); ++a) f[static_cast<Eigen::Index>(a)] = s * m.actuators[a].force;
}

// Net joint torque of tendons and springs at q: J_d' f - k (q - q0).
// True when no tendon segment joins two links (pulleys, or routing points
// on one link): J_d is then the same at every posture.
bool constant_tendon_jacobian(const model::ResolvedActuation &act) {
  for (const auto &r : act.routes)
    for (std::size_t k = 0; k + 1 < r.points.size(); ++k)
      if (r.links[k] != r.links[k + 1]) return false;
  return true;
}

// The free joints' torque residual at q. With a constant tendon Jacobian
// (`constant`), J_d is formed on a solve's first call (`have_jd` false) and
// reused, and no forward kinematics is needed: the same numbers, without a
// kinematics pass per Newton and difference step (a third of a closing on
// sdm4f).
//
// With `constant` (and not `plain`), the tendon torques J_d' f are formed
// with J_d into `tendon` and reused too. The same numbers: Eigen forms the
// product of J_d' f - k (q - q0) into a temporary by the same matrix-vector
// kernel before the differences, so the kept product is that temporary.
bool actuation_residual(const model::HandModel &m, const model::ResolvedActuation &act, const Eigen::VectorXd &forces,
                        const Eigen::VectorXd &q, FreeEquilibriumWork &w, Eigen::VectorXd &r, bool constant,
                        bool &have_jd) {
  bool ok = true;
  if (!constant || !have_jd || w.Jd.rows() != act.actuators || w.Jd.cols() != m.dofs()) {
    if (!constant) model::forward_kinematics(m, q, w.poses);
    ok = model::tendon_jacobian(m, act, w.poses, w.Jd);  // with `constant`, no segment reads `poses`
    have_jd = true;
    if (constant && !w.plain) w.tendon.noalias() = w.Jd.transpose() * forces;
  }
  if (constant && !w.plain)
    r = w.tendon - act.stiffness.cwiseProduct(q - act.rest);
  else
    r = w.Jd.transpose() * forces - act.stiffness.cwiseProduct(q - act.rest);
  return ok;
}

// Whether J is diagonal and every pivot of its full-pivoting LU would count
// as nonzero (Eigen's default threshold, |J_aa| > eps n max|J_bb|, the test
// FullPivLU::rank() makes). On such a J the LU is the diagonal itself (the
// pivots are its entries, every multiplier and update is zero), and its
// solve divides each right-hand side entry by its pivot (leaving an exact
// zero as it is): the numbers diagonal_step gives.
bool diagonal_full_rank(const Eigen::MatrixXd &J) {
  const Eigen::Index n = J.rows();
  double largest = 0;
  for (Eigen::Index b = 0; b < n; ++b)
    for (Eigen::Index a = 0; a < n; ++a)
      if (a != b && J(a, b) != 0) return false;
  for (Eigen::Index a = 0; a < n; ++a) largest = std::max(largest, std::abs(J(a, a)));
  const double threshold = largest * (Eigen::NumTraits<double>::epsilon() * static_cast<double>(n));
  for (Eigen::Index a = 0; a < n; ++a)
    if (!(std::abs(J(a, a)) > threshold)) return false;
  return true;
}

// The Newton step -J^-1 rf for a diagonal_full_rank J.
void diagonal_step(const Eigen::MatrixXd &J, const Eigen::VectorXd &rf, Eigen::VectorXd &step) {
  step.resize(rf.size());
  for (Eigen::Index a = 0; a < rf.size(); ++a) {
    const double c = -rf[a];
    step[a] = c != 0 ? c / J(a, a) : c;
  }
}

double lower_limit(const model::HandModel &m, int dof) {
  return m.joints[static_cast<std::size_t>(m.dof_joints[static_cast<std::size_t>(dof)])].lower;
}
double upper_limit(const model::HandModel &m, int dof) {
  return m.joints[static_cast<std::size_t>(m.dof_joints[static_cast<std::size_t>(dof)])].upper;
}

}  // namespace

bool free_equilibrium(const model::HandModel &m, const model::ResolvedActuation &act, double s,
                      const std::vector<char> &fixed, Eigen::VectorXd &q, int max_iterations,
                      std::vector<int> *at_limit) {
  FreeEquilibriumWork work;
  return free_equilibrium(m, act, s, fixed, q, max_iterations, at_limit, work);
}

bool free_equilibrium(const model::HandModel &m, const model::ResolvedActuation &act, double s,
                      const std::vector<char> &fixed, Eigen::VectorXd &q, int max_iterations,
                      std::vector<int> *at_limit, FreeEquilibriumWork &w) {
  const int n = m.dofs();
  actuator_forces(m, s, w.forces);
  const Eigen::VectorXd &forces = w.forces;
  std::vector<int> &limit = w.limit;
  limit.assign(static_cast<std::size_t>(n), 0);
  Eigen::MatrixXd &J = w.J;
  Eigen::VectorXd &r = w.r, &rp = w.rp, &rm = w.rm;
  bool have_jd = false, have_jacobian = false;
  const bool constant = constant_tendon_jacobian(act);
  for (int it = 0; it < max_iterations; ++it) {
    std::vector<int> &free = w.free;
    free.clear();
    for (int i = 0; i < n; ++i)
      if (!fixed[static_cast<std::size_t>(i)] && limit[static_cast<std::size_t>(i)] == 0) free.push_back(i);
    if (!actuation_residual(m, act, forces, q, w, r, constant, have_jd)) return false;
    // Release a limit the torque no longer presses against.
    bool released = false;
    for (int i = 0; i < n; ++i) {
      int &l = limit[static_cast<std::size_t>(i)];
      if ((l > 0 && r[i] < 0) || (l < 0 && r[i] > 0)) l = 0, released = true;
    }
    if (released) continue;
    const int nf = static_cast<int>(free.size());
    if (nf == 0) break;
    Eigen::VectorXd &rf = w.rf;
    rf.resize(nf);
    for (int a = 0; a < nf; ++a) rf[a] = r[free[static_cast<std::size_t>(a)]];
    // Jacobian of the free rows by central differences (a few dofs; tendon
    // torques are smooth where segments have length), formed once per free
    // set and then reused (chord method): the posture moves little per call.
    if (!have_jacobian || J.rows() != nf || w.jacobian_for != free) {
      J.resize(nf, nf);
      for (int b = 0; b < nf; ++b) {
        const int i = free[static_cast<std::size_t>(b)];
        const double h = 1e-6;
        Eigen::VectorXd &qp = w.qp, &qm = w.qm;
        qp = q;
        qm = q;
        qp[i] += h;
        qm[i] -= h;
        if (!actuation_residual(m, act, forces, qp, w, rp, constant, have_jd) ||
            !actuation_residual(m, act, forces, qm, w, rm, constant, have_jd))
          return false;
        for (int a = 0; a < nf; ++a)
          J(a, b) = (rp[free[static_cast<std::size_t>(a)]] - rm[free[static_cast<std::size_t>(a)]]) / (2 * h);
      }
      w.diagonal = constant && !w.plain && diagonal_full_rank(J);
      if (!w.diagonal) w.lu.compute(J);
      w.jacobian_for = free;
      have_jacobian = true;
    }
    Eigen::VectorXd &step = w.step;
    if (w.diagonal)
      diagonal_step(J, rf, step);
    else
      step = w.lu.solve(-rf);
    if (!step.allFinite()) return false;
    double largest = 0;
    bool clamped = false;
    for (int a = 0; a < nf; ++a) {
      const int i = free[static_cast<std::size_t>(a)];
      q[i] += step[a];
      largest = std::max(largest, std::abs(step[a]));
      if (q[i] > upper_limit(m, i)) q[i] = upper_limit(m, i), limit[static_cast<std::size_t>(i)] = 1, clamped = true;
      if (q[i] < lower_limit(m, i)) q[i] = lower_limit(m, i), limit[static_cast<std::size_t>(i)] = -1, clamped = true;
    }
    if (!clamped && largest < 1e-14) {
      if (at_limit) *at_limit = limit;
      return true;
    }
  }
  if (at_limit) *at_limit = limit;
  // A last check: converged if the free residual is negligible against the
  // springs' scale.
  if (!actuation_residual(m, act, forces, q, w, r, constant, have_jd)) return false;
  for (int i = 0; i < n; ++i)
    if (!fixed[static_cast<std::size_t>(i)] && limit[static_cast<std::size_t>(i)] == 0 &&
        std::abs(r[i]) > 1e-12 * std::max(1.0, act.stiffness[i]))
      return false;
  return true;
}

}  // namespace eigenhand::sim
