#include "lib/sim/closing.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "lib/blocks/grasp_blocks.hpp"
#include "lib/geometry/contact_patch.hpp"
#include "lib/model/kinematics.hpp"
#include "lib/model/tendon.hpp"
#include "lib/quality/gws.hpp"

namespace eigenhand::sim {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Joints between the palm and `link`, nearest first (including fixed ones).
std::vector<int> joints_to_root(const model::HandModel &m, int link) {
  std::vector<int> path;
  for (int j = m.links[static_cast<std::size_t>(link)].parent_joint; j >= 0;
       j = m.links[static_cast<std::size_t>(m.joints[static_cast<std::size_t>(j)].parent_link)].parent_joint)
    path.push_back(j);
  return path;
}

Eigen::VectorXd actuator_forces(const model::HandModel &m, double s) {
  Eigen::VectorXd f(static_cast<Eigen::Index>(m.actuators.size()));
  for (std::size_t a = 0; a < m.actuators.size(); ++a) f[static_cast<Eigen::Index>(a)] = s * m.actuators[a].force;
  return f;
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
// (`constant`), J_d is formed on the first call (Jd empty) and reused, and
// no forward kinematics is needed: the same numbers, without a kinematics
// pass per Newton and difference step (a third of a closing on sdm4f).
bool actuation_residual(const model::HandModel &m, const model::ResolvedActuation &act, const Eigen::VectorXd &forces,
                        const Eigen::VectorXd &q, std::vector<Eigen::Isometry3d> &poses, Eigen::MatrixXd &Jd,
                        Eigen::VectorXd &r, bool constant) {
  bool ok = true;
  if (!constant || Jd.rows() != act.actuators || Jd.cols() != m.dofs()) {
    if (!constant) model::forward_kinematics(m, q, poses);
    ok = model::tendon_jacobian(m, act, poses, Jd);  // with `constant`, no segment reads `poses`
  }
  r = Jd.transpose() * forces - act.stiffness.cwiseProduct(q - act.rest);
  return ok;
}

double lower_limit(const model::HandModel &m, int dof) {
  return m.joints[static_cast<std::size_t>(m.dof_joints[static_cast<std::size_t>(dof)])].lower;
}
double upper_limit(const model::HandModel &m, int dof) {
  return m.joints[static_cast<std::size_t>(m.dof_joints[static_cast<std::size_t>(dof)])].upper;
}

// +1 if dof's posture is its upper limit, -1 if its lower, 0 otherwise
// (within 1e-9, the pool format's test: a limit the closing clamped a joint
// to is met exactly).
int limit_side(const model::HandModel &m, int dof, double q) {
  if (std::abs(q - upper_limit(m, dof)) <= 1e-9) return 1;
  if (std::abs(q - lower_limit(m, dof)) <= 1e-9) return -1;
  return 0;
}

// The contact normal at nearest points p (link a, object b), base frame,
// pointing from the link into the object.
Eigen::Vector3d contact_normal(const geometry::Proximity &p, const geometry::CollisionMesh &object,
                               const Eigen::Isometry3d &object_pose) {
  const Eigen::Vector3d d = p.point_b - p.point_a;
  if (d.norm() > 1e-12) return d.normalized();
  // Touching exactly: the object triangle's inward normal.
  const auto &om = object.mesh();
  const Eigen::Vector3i t = om.triangles.row(p.triangle_b).transpose();
  const Eigen::Vector3d a = om.vertices.row(t[0]).transpose(), b = om.vertices.row(t[1]).transpose(),
                        c = om.vertices.row(t[2]).transpose();
  return -(object_pose.linear() * (b - a).cross(c - a)).normalized();
}

}  // namespace

const char *to_string(ClosingStatus s) {
  switch (s) {
    case ClosingStatus::stable:
      return "stable";
    case ClosingStatus::unbalanced:
      return "unbalanced";
    case ClosingStatus::slip:
      return "slip";
    case ClosingStatus::closing_slip:
      return "closing_slip";
    case ClosingStatus::closing_unbalanced:
      return "closing_unbalanced";
    case ClosingStatus::low_epsilon:
      return "low_epsilon";
    case ClosingStatus::no_contact:
      return "no_contact";
    case ClosingStatus::initial_collision:
      return "initial_collision";
    case ClosingStatus::step_limit:
      return "step_limit";
    case ClosingStatus::solver_failure:
      return "solver_failure";
  }
  return "unknown";
}

bool is_stable(ClosingStatus s) { return s == ClosingStatus::stable; }

pool::Grasp closing_grasp(const ClosingResult &c, const Eigen::Vector3d &object_origin, std::string id, std::string object) {
  pool::Grasp g;
  g.id = std::move(id);
  g.object = std::move(object);
  g.q = c.q;
  g.object_origin = object_origin;
  g.contacts = c.contacts;
  g.stops = c.stops;
  return g;
}

bool ClosingSettings::IsValid(std::string *why) const {
  auto bad = [&](const char *w) {
    if (why) *why = w;
    return false;
  };
  if (!(contact_tolerance > 0 && std::isfinite(contact_tolerance))) return bad("contact_tolerance must be > 0");
  if (!(max_joint_step > 0 && std::isfinite(max_joint_step))) return bad("max_joint_step must be > 0");
  if (!(unbalance_limit >= 0)) return bad("unbalance_limit must be >= 0");
  if (!(min_epsilon >= 0 && std::isfinite(min_epsilon))) return bad("min_epsilon must be finite and >= 0");
  if (!(friction >= 0 && std::isfinite(friction))) return bad("friction must be finite and >= 0");
  if (!(torsion >= 0 && std::isfinite(torsion))) return bad("torsion must be finite and >= 0");
  // 64 as in pools (pool_loader.cpp): finer cones change nothing measurable and the GWS hull grows with them.
  if (friction_edges < 3 || gws_friction_edges < 3 || friction_edges > 64 || gws_friction_edges > 64)
    return bad("friction_edges and gws_friction_edges must be between 3 and 64");
  if (max_steps < 1 || max_newton_iterations < 1) return bad("max_steps and max_newton_iterations must be >= 1");
  model::ContactModel cm;
  if (!contact_model.empty() && !model::contact_model_from_string(contact_model, &cm))
    return bad("contact_model must be pcwf or soft");
  for (const auto *set : {&loads, &capacity_loads})
    for (const ObjectLoad &l : *set)
      if (!l.force.allFinite() || !l.point.allFinite()) return bad("every load's force and point must be finite");
  if (!(capacity_limit > 0 && std::isfinite(capacity_limit)) || !(capacity_tolerance > 0 && capacity_tolerance < 1))
    return bad("capacity_limit must be finite and > 0, capacity_tolerance in (0, 1)");
  return qp.IsValid(why);
}

HandGeometry make_hand_geometry(const model::HandModel &m, std::vector<geometry::Mesh> meshes) {
  HandGeometry h;
  h.reach.setZero(m.dofs(), static_cast<Eigen::Index>(m.links.size()));
  for (std::size_t l = 0; l < m.links.size(); ++l) {
    h.links.emplace_back(meshes[l]);
    // Distance from the axis of joint path[k] to a point of link l is at most
    // the chain of joint offsets from that joint down to l plus l's radius.
    double reach = h.links.back().radius();
    for (const int j : joints_to_root(m, static_cast<int>(l))) {
      const model::Joint &joint = m.joints[static_cast<std::size_t>(j)];
      if (const int d = joint.driving_dof(); d >= 0)  // a mimic joint moves l by |multiplier| times as much
        h.reach(d, static_cast<Eigen::Index>(l)) +=
            std::abs(joint.dof_factor()) * (joint.type == model::JointType::prismatic ? 1.0 : reach);
      reach += joint.origin.translation().norm();
      if (joint.type == model::JointType::prismatic) reach += std::max(std::abs(joint.lower), std::abs(joint.upper));
    }
  }
  return h;
}

bool free_equilibrium(const model::HandModel &m, const model::ResolvedActuation &act, double s,
                      const std::vector<char> &fixed, Eigen::VectorXd &q, int max_iterations,
                      std::vector<int> *at_limit) {
  const int n = m.dofs();
  const Eigen::VectorXd forces = actuator_forces(m, s);
  std::vector<int> limit(static_cast<std::size_t>(n), 0);
  std::vector<Eigen::Isometry3d> poses;
  Eigen::MatrixXd Jd;
  Eigen::VectorXd r, rp, rm;
  Eigen::MatrixXd J;
  Eigen::FullPivLU<Eigen::MatrixXd> lu;
  std::vector<int> jacobian_for;
  const bool constant = constant_tendon_jacobian(act);
  for (int it = 0; it < max_iterations; ++it) {
    std::vector<int> free;
    for (int i = 0; i < n; ++i)
      if (!fixed[static_cast<std::size_t>(i)] && limit[static_cast<std::size_t>(i)] == 0) free.push_back(i);
    if (!actuation_residual(m, act, forces, q, poses, Jd, r, constant)) return false;
    // Release a limit the torque no longer presses against.
    bool released = false;
    for (int i = 0; i < n; ++i) {
      int &l = limit[static_cast<std::size_t>(i)];
      if ((l > 0 && r[i] < 0) || (l < 0 && r[i] > 0)) l = 0, released = true;
    }
    if (released) continue;
    const int nf = static_cast<int>(free.size());
    if (nf == 0) break;
    Eigen::VectorXd rf(nf);
    for (int a = 0; a < nf; ++a) rf[a] = r[free[static_cast<std::size_t>(a)]];
    // Jacobian of the free rows by central differences (a few dofs; tendon
    // torques are smooth where segments have length), formed once per free
    // set and then reused (chord method): the posture moves little per call.
    if (J.rows() != nf || jacobian_for != free) {
      J.resize(nf, nf);
      for (int b = 0; b < nf; ++b) {
        const int i = free[static_cast<std::size_t>(b)];
        const double h = 1e-6;
        Eigen::VectorXd qp = q, qm = q;
        qp[i] += h;
        qm[i] -= h;
        if (!actuation_residual(m, act, forces, qp, poses, Jd, rp, constant) ||
            !actuation_residual(m, act, forces, qm, poses, Jd, rm, constant))
          return false;
        for (int a = 0; a < nf; ++a)
          J(a, b) = (rp[free[static_cast<std::size_t>(a)]] - rm[free[static_cast<std::size_t>(a)]]) / (2 * h);
      }
      lu.compute(J);
      jacobian_for = free;
    }
    const Eigen::VectorXd step = lu.solve(-rf);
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
  if (!actuation_residual(m, act, forces, q, poses, Jd, r, constant)) return false;
  for (int i = 0; i < n; ++i)
    if (!fixed[static_cast<std::size_t>(i)] && limit[static_cast<std::size_t>(i)] == 0 &&
        std::abs(r[i]) > 1e-12 * std::max(1.0, act.stiffness[i]))
      return false;
  return true;
}

ClosingResult simulate_closing(const model::HandModel &m, const std::vector<double> &values, const HandGeometry &hand,
                               const geometry::CollisionMesh &object, const Eigen::Isometry3d &object_pose,
                               const Eigen::Vector3d &object_origin, const ClosingSettings &st) {
  const auto t0 = std::chrono::steady_clock::now();
  ClosingResult res;
  auto finish = [&](ClosingStatus status, std::string message) -> ClosingResult {
    res.status = status;
    res.message = std::move(message);
    res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return std::move(res);
  };
  std::string why;
  if (!st.IsValid(&why)) return finish(ClosingStatus::solver_failure, "settings: " + why);
  if (hand.links.size() != m.links.size())
    return finish(ClosingStatus::solver_failure, "hand geometry is for another design");
  double force = 0;
  for (const auto &a : m.actuators) {
    if (force > 0 && a.force != force)
      return finish(ClosingStatus::solver_failure,
                    "closing needs every actuator at the same force (the QP "
                    "takes one tension)");
    force = a.force;
  }
  model::ContactModel cmodel = m.contact_model;
  if (!st.contact_model.empty()) model::contact_model_from_string(st.contact_model, &cmodel);

  const int n = m.dofs();
  const int nl = static_cast<int>(m.links.size());
  const model::ResolvedActuation act = model::resolve_actuation(m, values);
  std::vector<std::vector<int>> link_dofs(static_cast<std::size_t>(nl));  // dofs that move each link
  for (int l = 0; l < nl; ++l)
    for (const int j : joints_to_root(m, l))
      if (const int d = m.joints[static_cast<std::size_t>(j)].driving_dof(); d >= 0)  // a mimic joint: its master's
        if (std::find(link_dofs[static_cast<std::size_t>(l)].begin(), link_dofs[static_cast<std::size_t>(l)].end(), d) ==
            link_dofs[static_cast<std::size_t>(l)].end())
          link_dofs[static_cast<std::size_t>(l)].push_back(d);

  // Start at the springs' rest, inside the limits.
  Eigen::VectorXd q = act.rest;
  for (int i = 0; i < n; ++i) q[i] = std::clamp(q[i], lower_limit(m, i), upper_limit(m, i));
  std::vector<char> fixed(static_cast<std::size_t>(n),
                          0);  // stopped by a contact
  std::vector<int> limit;
  if (!free_equilibrium(m, act, 0.0, fixed, q, st.max_newton_iterations, &limit))
    return finish(ClosingStatus::solver_failure, "no spring equilibrium at zero actuation");
  res.stopped.assign(static_cast<std::size_t>(n), 0);

  std::vector<Eigen::Isometry3d> poses;
  model::forward_kinematics(m, q, poses);
  std::vector<double> gap(static_cast<std::size_t>(nl),
                          std::numeric_limits<double>::infinity());  // lower bounds on distances
  std::vector<char> exact(static_cast<std::size_t>(nl), 0), touching(static_cast<std::size_t>(nl), 0);
  std::vector<geometry::Proximity> last(static_cast<std::size_t>(nl));
  // Each link's last nearest triangle starts its next search (the same
  // answer, sooner: MeshQuery::nearest_to_box).
  std::vector<int> hint(static_cast<std::size_t>(nl), -1);
  auto query = [&](int l) {
    ++res.distance_queries;
    const geometry::Proximity p =
        geometry::proximity(hand.links[static_cast<std::size_t>(l)], poses[static_cast<std::size_t>(l)], object,
                            object_pose, hint[static_cast<std::size_t>(l)]);
    if (!p.colliding) hint[static_cast<std::size_t>(l)] = p.triangle_b;
    gap[static_cast<std::size_t>(l)] = p.colliding ? -1.0 : p.distance;
    exact[static_cast<std::size_t>(l)] = 1;
    last[static_cast<std::size_t>(l)] = p;
    return p;
  };

  pool::Grasp grasp;
  grasp.id = "closing";
  grasp.object_origin = object_origin;
  blocks::GraspBlocks blocks;
  // At a contact event: the joints that carry contact forces (stopped by a
  // contact), each on its stop if it rests on a limit (the `limit` flags
  // follow only the free joints: a stopped joint's stop is read from its
  // posture).
  auto qp_settings = [&](double s, const Eigen::Matrix<double, 6, 1>& load) {
    analysis::EquilibriumSettings qs = st.qp;
    qs.external_wrench = load;
    qs.tendon_force = s * force;
    qs.balanced_dofs = std::vector<int>{};
    qs.stops.clear();
    for (int i = 0; i < n; ++i)
      if (fixed[static_cast<std::size_t>(i)]) {
        qs.balanced_dofs->push_back(i);
        if (const int side = limit_side(m, i, q[i])) qs.stops.emplace_back(i, side);
      }
    return qs;
  };
  // The final grasp is judged as the analysis of a pool judges it (the
  // pool the commands write, with ClosingResult::stops): every joint
  // balanced, every joint at a limit on its stop. A joint still moving
  // freely has no contact beyond it and sits at its tendon-spring
  // equilibrium (its row holds 0 = Newton's residual, far below the
  // solver's feasibility tolerance).
  auto final_settings = [&](const Eigen::Matrix<double, 6, 1>& load) {
    analysis::EquilibriumSettings qs = st.qp;
    qs.external_wrench = load;
    qs.tendon_force = force;
    qs.balanced_dofs.reset();
    qs.stops = res.stops;
    return qs;
  };
  // The QPs along the closing start from the previous one's forces: the
  // contacts so far keep their columns (new ones are appended, at zero), and
  // stops are matched by joint. Near the new solution, though not feasible
  // for it (more joints balanced, another tension): phase 1 starts there.
  Eigen::VectorXd prev_y;
  Eigen::Index prev_ng = 0;
  std::vector<std::pair<int, int>> prev_stops;
  auto solve_qp = [&](double s, const Eigen::Matrix<double, 6, 1>& load) {
    grasp.q = q;
    blocks::build_grasp_blocks(m, act, grasp, st.friction_edges, blocks);
    analysis::EquilibriumSettings qs = qp_settings(s, load);
    const Eigen::Index ng = blocks.generators(), ns = static_cast<Eigen::Index>(qs.stops.size());
    if (prev_y.size() && ng >= prev_ng) {
      qs.start = Eigen::VectorXd::Zero(ng + ns);  // (tensions are fixed: no columns)
      qs.start.head(prev_ng) = prev_y.head(prev_ng);
      for (Eigen::Index k = 0; k < ns; ++k)
        for (std::size_t j = 0; j < prev_stops.size(); ++j)
          if (prev_stops[j] == qs.stops[static_cast<std::size_t>(k)]) qs.start[ng + k] = prev_y[prev_ng + static_cast<Eigen::Index>(j)];
    }
    analysis::EquilibriumResult e = analysis::analyze_equilibrium(m, blocks, qs);
    if (e.y.size() == ng + ns && e.y.allFinite()) {
      prev_y = e.y;
      prev_ng = ng;
      prev_stops = qs.stops;
    }
    return e;
  };
  // Registers a touch on link l (nearest points p), stops the joints up to
  // the palm, solves the QP. Returns false when Algorithm 2 gives up.
  auto touch = [&](int l, const geometry::Proximity &p, double s) -> bool {
    touching[static_cast<std::size_t>(l)] = 1;
    const Eigen::Vector3d nrm = contact_normal(p, object, object_pose);
    const Eigen::Isometry3d inv = poses[static_cast<std::size_t>(l)].inverse();
    std::vector<Eigen::Vector3d> points{p.point_a};
    if (st.contact_patches) {
      geometry::PatchSettings ps;
      ps.band = 2 * st.contact_tolerance;
      points = geometry::contact_patch(hand.links[static_cast<std::size_t>(l)], poses[static_cast<std::size_t>(l)],
                                       object, object_pose, p, nrm, ps);
    }
    for (const Eigen::Vector3d &x : points) {
      pool::Contact c;
      c.link = l;
      c.position = inv * x;
      c.normal = (inv.linear() * nrm).normalized();
      c.friction = st.friction;
      c.model = cmodel;
      c.torsion = cmodel == model::ContactModel::soft ? st.torsion : 0.0;
      grasp.contacts.push_back(c);
    }
    for (const int d : link_dofs[static_cast<std::size_t>(l)]) {
      fixed[static_cast<std::size_t>(d)] = 1;
      res.stopped[static_cast<std::size_t>(d)] = 1;
    }
    const analysis::EquilibriumResult e = solve_qp(s, st.qp.external_wrench);
    ContactEvent ev{s, l, p.point_a, nrm, e.status, e.status == analysis::GraspStatus::slip ? kNaN : e.unbalanced};
    res.events.push_back(ev);
    if (e.status == analysis::GraspStatus::solver_failure) {
      res.message = "QP at a contact event: " + e.message;
      res.status = ClosingStatus::solver_failure;
      return false;
    }
    if (e.status == analysis::GraspStatus::slip) {
      if (st.hold_object) return true;
      res.status = ClosingStatus::closing_slip;
      return false;
    }
    res.max_unbalance = std::max(res.max_unbalance, e.unbalanced);
    if (e.unbalanced > st.unbalance_limit * force && !st.hold_object) {
      res.status = ClosingStatus::closing_unbalanced;
      return false;
    }
    return true;
  };
  auto end_state = [&](double s) {
    res.q = q;
    res.contacts = grasp.contacts;
    res.actuation = s;
    for (int i = 0; i < n; ++i)
      if (!fixed[static_cast<std::size_t>(i)] && limit[static_cast<std::size_t>(i)] != 0)
        res.stopped[static_cast<std::size_t>(i)] = 2;
    res.stops.clear();
    for (int i = 0; i < n; ++i)
      if (const int side = limit_side(m, i, q[i])) res.stops.emplace_back(i, side);
    res.min_distance = std::numeric_limits<double>::infinity();
    for (int l = 0; l < nl; ++l)
      if (!hand.links[static_cast<std::size_t>(l)].empty())
        res.min_distance = std::min(res.min_distance, query(l).distance);
  };

  // The start: nothing may intersect; anything within the tolerance touches.
  for (int l = 0; l < nl; ++l) {
    if (hand.links[static_cast<std::size_t>(l)].empty()) continue;
    const geometry::Proximity p = query(l);
    if (p.colliding)
      return finish(ClosingStatus::initial_collision,
                    "link '" + m.links[static_cast<std::size_t>(l)].name + "' intersects the object at the start");
  }
  // A link that cannot move (the palm) touches at once; a moving link within
  // the tolerance touches only when its motion presses into the object
  // (decided at its first step below).
  for (int l = 0; l < nl; ++l)
    if (!hand.links[static_cast<std::size_t>(l)].empty() && link_dofs[static_cast<std::size_t>(l)].empty() &&
        gap[static_cast<std::size_t>(l)] <= st.contact_tolerance) {
      if (!touch(l, last[static_cast<std::size_t>(l)], 0.0)) {
        end_state(0.0);
        return finish(res.status, res.message);
      }
    }

  double s = 0.0, ds = 1.0 / 64;
  const double half = 0.5 * st.contact_tolerance;
  auto record = [&] {
    if (st.trace) res.trace.push_back({s, q, static_cast<int>(grasp.contacts.size())});
  };
  record();
  Eigen::VectorXd qn;
  std::vector<int> limit_n;
  std::vector<Eigen::Isometry3d> next_poses;
  std::vector<char> leaving(static_cast<std::size_t>(nl), 0);  // within the tolerance but moving away this step
  std::vector<geometry::Proximity> next_last(static_cast<std::size_t>(nl));
  while (s < 1.0) {
    bool any_free = false;
    for (int i = 0; i < n; ++i)
      any_free |= !fixed[static_cast<std::size_t>(i)] && limit[static_cast<std::size_t>(i)] == 0;
    if (!any_free) break;
    if (++res.steps > st.max_steps) {
      end_state(s);
      return finish(ClosingStatus::step_limit, "closing took more than max_steps advancement steps");
    }
    ds = std::min(ds, 1.0 - s);
    bool accepted = false, touched = false;
    while (!accepted && !touched) {
      if (ds < 1e-15) {
        end_state(s);
        return finish(ClosingStatus::solver_failure, "actuation step underflow: the posture cannot advance");
      }
      const double sn = s + ds >= 1.0 - 1e-15 ? 1.0 : s + ds;
      qn = q;
      if (!free_equilibrium(m, act, sn, fixed, qn, st.max_newton_iterations, &limit_n)) {
        ds *= 0.5;
        continue;
      }
      const Eigen::VectorXd dq = (qn - q).cwiseAbs();
      if (dq.maxCoeff() > st.max_joint_step) {
        ds *= std::max(0.1, 0.9 * st.max_joint_step / dq.maxCoeff());
        continue;
      }
      // Conservative advancement: the step may not bring any moving link
      // closer than half the tolerance to the object.
      double shrink = 1.0;
      bool have_next_poses = false;
      std::fill(leaving.begin(), leaving.end(), 0);
      for (int l = 0; l < nl && !touched; ++l) {
        if (hand.links[static_cast<std::size_t>(l)].empty() || touching[static_cast<std::size_t>(l)]) continue;
        double bound = 0;
        for (const int d : link_dofs[static_cast<std::size_t>(l)]) bound += dq[d] * hand.reach(d, l);
        if (bound <= 0 || bound <= gap[static_cast<std::size_t>(l)] - half) continue;
        geometry::Proximity p;
        if (!exact[static_cast<std::size_t>(l)]) {
          p = query(l);
          if (p.colliding) {
            end_state(s);
            return finish(ClosingStatus::solver_failure, "link '" + m.links[static_cast<std::size_t>(l)].name +
                                                             "' entered the object (advancement bound violated)");
          }
        } else {
          p = last[static_cast<std::size_t>(l)];
        }
        if (gap[static_cast<std::size_t>(l)] <= st.contact_tolerance) {
          // Within the tolerance: the link touches only if this step presses
          // it into the object. It leaves (and the step goes on) when its
          // nearest point moves away along the normal and the distance after
          // the step is no smaller: the distance of convex pieces along such
          // a path does not dip in between, so nothing passes through.
          if (!have_next_poses) model::forward_kinematics(m, qn, next_poses), have_next_poses = true;
          const Eigen::Vector3d moved =
              next_poses[static_cast<std::size_t>(l)] * (poses[static_cast<std::size_t>(l)].inverse() * p.point_a);
          const bool away = (moved - p.point_a).dot(contact_normal(p, object, object_pose)) < 0;
          if (away) {
            ++res.distance_queries;
            const geometry::Proximity pn =
                geometry::proximity(hand.links[static_cast<std::size_t>(l)], next_poses[static_cast<std::size_t>(l)],
                                    object, object_pose, hint[static_cast<std::size_t>(l)]);
            if (!pn.colliding && pn.distance >= p.distance) {
              leaving[static_cast<std::size_t>(l)] = 1;
              next_last[static_cast<std::size_t>(l)] = pn;
              continue;
            }
          }
          touched = true;
          if (!touch(l, p, s)) {
            end_state(s);
            return finish(res.status, res.message);
          }
          continue;
        }
        if (bound <= gap[static_cast<std::size_t>(l)] - half) continue;
        shrink = std::min(shrink, std::max(0.05, 0.95 * (gap[static_cast<std::size_t>(l)] - half) / bound));
      }
      if (touched) break;
      if (shrink < 1.0) {
        ds *= shrink;
        continue;
      }
      // Accept.
      for (int l = 0; l < nl; ++l) {
        if (leaving[static_cast<std::size_t>(l)]) {  // measured at the new posture
          last[static_cast<std::size_t>(l)] = next_last[static_cast<std::size_t>(l)];
          gap[static_cast<std::size_t>(l)] = last[static_cast<std::size_t>(l)].distance;
          exact[static_cast<std::size_t>(l)] = 1;
          continue;
        }
        double bound = 0;
        for (const int d : link_dofs[static_cast<std::size_t>(l)]) bound += dq[d] * hand.reach(d, l);
        if (bound > 0) gap[static_cast<std::size_t>(l)] -= bound, exact[static_cast<std::size_t>(l)] = 0;
      }
      q = qn;
      limit = limit_n;
      s = sn;
      model::forward_kinematics(m, q, poses);
      accepted = true;
      record();
      ds *= 2;
    }
  }
  end_state(s);
  if (grasp.contacts.empty()) return finish(ClosingStatus::no_contact, "the hand closed without touching the object");

  // The grasp: actuation set to the design's level with the posture frozen.
  grasp.q = q;
  grasp.stops = res.stops;
  blocks::build_grasp_blocks(m, act, grasp, st.friction_edges, blocks);
  // No warm start: the optimal forces of these degenerate QPs are not unique
  // and the verdict compares the residual with their sum; solved from the
  // same start as a pool's analysis solves it, the verdict is the same.
  res.final_qp = analysis::analyze_equilibrium(m, blocks, final_settings(st.qp.external_wrench));
  const analysis::EquilibriumResult &e = res.final_qp;
  res.final_unbalance = e.status == analysis::GraspStatus::slip ? kNaN : e.unbalanced;
  // The loaded QPs: the final grasp's blocks (just built above, at the
  // same posture) with another external wrench, warm-started from its optimum.
  if (e.status == analysis::GraspStatus::stable || e.status == analysis::GraspStatus::unbalanced)
    for (const ObjectLoad &l : st.loads) {
      Eigen::Matrix<double, 6, 1> w;
      w << l.force, (object_pose * l.point - object_origin).cross(l.force);
      analysis::EquilibriumSettings qs = final_settings(w);
      qs.start = e.y;  // same constraints: the unloaded optimum is feasible
      res.load_qp.push_back(analysis::analyze_equilibrium(m, blocks, qs));
    }
  if (e.status == analysis::GraspStatus::stable && !st.capacity_loads.empty()) {
    analysis::EquilibriumSettings qs = final_settings(st.qp.external_wrench);
    qs.start = e.y;
    for (const ObjectLoad &l : st.capacity_loads) {
      Eigen::Matrix<double, 6, 1> w;
      w << l.force, (object_pose * l.point - object_origin).cross(l.force);
      res.load_capacity.push_back(
          analysis::load_capacity(m, blocks, qs, w, st.capacity_limit, st.capacity_tolerance));
    }
  }
  // Epsilon (a 6-D hull, most of a closing's cost) only prunes balanced
  // grasps (and is taken for the others only on request).
  res.epsilon = kNaN;
  switch (e.status) {
    case analysis::GraspStatus::slip:
      return finish(ClosingStatus::slip, "");
    case analysis::GraspStatus::unbalanced:
      if (st.epsilon_when_unbalanced) {
        if (st.gws_friction_edges != st.friction_edges) blocks::build_grasp_blocks(m, act, grasp, st.gws_friction_edges, blocks);
        res.epsilon = quality::grasp_epsilon(m, grasp, blocks).epsilon;
      }
      return finish(ClosingStatus::unbalanced, "");
    case analysis::GraspStatus::solver_failure:
      return finish(ClosingStatus::solver_failure, "final QP: " + e.message);
    case analysis::GraspStatus::stable:
      break;
  }
  if (st.gws_friction_edges != st.friction_edges) blocks::build_grasp_blocks(m, act, grasp, st.gws_friction_edges, blocks);
  const quality::GwsQuality gq = quality::grasp_epsilon(m, grasp, blocks);  // only epsilon prunes
  res.epsilon = gq.epsilon;
  if (gq.epsilon < st.min_epsilon) return finish(ClosingStatus::low_epsilon, gq.message);
  return finish(ClosingStatus::stable, "");
}

}  // namespace eigenhand::sim
