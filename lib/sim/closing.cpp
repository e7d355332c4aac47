#include "lib/sim/closing.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>

#include "lib/geometry/contact_patch.hpp"
#include "lib/blocks/grasp_blocks.hpp"
#include "lib/model/kinematics.hpp"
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

ClosingModel::ClosingModel(const model::HandModel &m, const std::vector<double> &values, const HandGeometry &h,
                           const ClosingSettings &st)
    : hand_model(m), hand(h), settings(st) {
  std::string why;
  if (!st.IsValid(&why)) {
    invalid = "settings: " + why;
    return;
  }
  if (h.links.size() != m.links.size()) {
    invalid = "hand geometry is for another design";
    return;
  }
  for (const auto &a : m.actuators) {
    if (force > 0 && a.force != force) {
      invalid = "closing needs every actuator at the same force (the QP takes one tension)";
      return;
    }
    force = a.force;
  }
  contact_model = m.contact_model;
  if (!st.contact_model.empty()) model::contact_model_from_string(st.contact_model, &contact_model);
  act = model::resolve_actuation(m, values);
  const int nl = static_cast<int>(m.links.size());
  link_dofs.assign(static_cast<std::size_t>(nl), {});
  for (int l = 0; l < nl; ++l) {
    std::vector<int> &dofs = link_dofs[static_cast<std::size_t>(l)];
    for (const int j : joints_to_root(m, l))
      if (const int d = m.joints[static_cast<std::size_t>(j)].driving_dof(); d >= 0)  // a mimic joint: its master's
        if (std::find(dofs.begin(), dofs.end(), d) == dofs.end()) dofs.push_back(d);
  }
}

namespace {

// ---- The phases of a closing, each over (model, object, data) ----

// Sets the result's status and message; the phase that calls it then ends
// the closing (returns false).
bool end_with(ClosingData &d, ClosingStatus status, std::string message) {
  d.result.status = status;
  d.result.message = std::move(message);
  return false;
}

// An upper bound on how far any point of link l moves for joint motions |dq|.
double motion_bound(const ClosingModel &cm, int l, const Eigen::VectorXd &dq) {
  double bound = 0;
  for (const int d : cm.link_dofs[static_cast<std::size_t>(l)]) bound += dq[d] * cm.hand.reach(d, l);
  return bound;
}

// Measures link l against the object at the current poses; the measured
// distance becomes its exact gap.
geometry::Proximity query(const ClosingModel &cm, const ClosingObject &ob, ClosingData &d, int l) {
  const auto li = static_cast<std::size_t>(l);
  ++d.result.distance_queries;
  const geometry::Proximity p = geometry::proximity(cm.hand.links[li], d.poses[li], ob.mesh, ob.pose, d.hint[li]);
  if (!p.colliding) d.hint[li] = p.triangle_b;
  d.gap[li] = p.colliding ? -1.0 : p.distance;
  d.exact[li] = 1;
  d.last[li] = p;
  return p;
}

// Empties `d` for a new run and finds the start: the springs' rest, inside
// the limits, at zero actuation.
bool start_posture(const ClosingModel &cm, const ClosingObject &ob, ClosingData &d) {
  const model::HandModel &m = cm.hand_model;
  const int n = m.dofs();
  const auto nl = m.links.size();
  d.q = cm.act.rest;
  for (int i = 0; i < n; ++i) d.q[i] = std::clamp(d.q[i], lower_limit(m, i), upper_limit(m, i));
  d.fixed.assign(static_cast<std::size_t>(n), 0);
  d.limit.clear();
  if (!free_equilibrium(m, cm.act, 0.0, d.fixed, d.q, cm.settings.max_newton_iterations, &d.limit, d.newton))
    return end_with(d, ClosingStatus::solver_failure, "no spring equilibrium at zero actuation");
  d.result.stopped.assign(static_cast<std::size_t>(n), 0);
  model::forward_kinematics(m, d.q, d.poses);
  d.gap.assign(nl, std::numeric_limits<double>::infinity());
  d.exact.assign(nl, 0);
  d.touching.assign(nl, 0);
  d.last.assign(nl, geometry::Proximity{});
  d.hint.assign(nl, -1);
  d.grasp = pool::Grasp{};
  d.grasp.id = "closing";
  d.grasp.object_origin = ob.origin;
  d.prev_y.resize(0);
  d.prev_ng = 0;
  d.prev_stops.clear();
  d.s = 0.0;
  d.ds = 1.0 / 64;
  d.qn.resize(0);
  d.limit_n.clear();
  d.next_poses.clear();
  d.leaving.assign(nl, 0);
  d.next_last.assign(nl, geometry::Proximity{});
  return true;
}

// At a contact event: the joints that carry contact forces (stopped by a
// contact), each on its stop if it rests on a limit (the `limit` flags
// follow only the free joints: a stopped joint's stop is read from its
// posture).
analysis::EquilibriumSettings event_qp_settings(const ClosingModel &cm, const ClosingData &d, double s,
                                                const Eigen::Matrix<double, 6, 1> &load) {
  analysis::EquilibriumSettings qs = cm.settings.qp;
  qs.external_wrench = load;
  qs.tendon_force = s * cm.force;
  // An event's QP is judged by its least residual only (its forces start the
  // next event's QP): the descent may skip the bounds the equalities hold
  // at zero (solvers/active_set_lsq.hpp), same residual to rounding.
  qs.active_set.skip_outside_span = true;
  qs.balanced_dofs = std::vector<int>{};
  qs.stops.clear();
  for (int i = 0; i < cm.hand_model.dofs(); ++i)
    if (d.fixed[static_cast<std::size_t>(i)]) {
      qs.balanced_dofs->push_back(i);
      if (const int side = limit_side(cm.hand_model, i, d.q[i])) qs.stops.emplace_back(i, side);
    }
  return qs;
}

// The final grasp is judged as the analysis of a pool judges it (the
// pool the commands write, with ClosingResult::stops): every joint
// balanced, every joint at a limit on its stop. A joint still moving
// freely has no contact beyond it and sits at its tendon-spring
// equilibrium (its row holds 0 = Newton's residual, far below the
// solver's feasibility tolerance).
analysis::EquilibriumSettings final_qp_settings(const ClosingModel &cm, const ClosingData &d,
                                                const Eigen::Matrix<double, 6, 1> &load) {
  analysis::EquilibriumSettings qs = cm.settings.qp;
  qs.external_wrench = load;
  qs.tendon_force = cm.force;
  qs.balanced_dofs.reset();
  qs.stops = d.result.stops;
  return qs;
}

// The QP of a contact event. The QPs along the closing start from the
// previous one's forces: the contacts so far keep their columns (new ones
// are appended, at zero), and stops are matched by joint. Near the new
// solution, though not feasible for it (more joints balanced, another
// tension): phase 1 starts there.
analysis::EquilibriumResult solve_event(const ClosingModel &cm, ClosingData &d, double s,
                                        const Eigen::Matrix<double, 6, 1> &load) {
  d.grasp.q = d.q;
  blocks::build_grasp_blocks(cm.hand_model, cm.act, d.grasp, cm.settings.friction_edges, d.blocks);
  analysis::EquilibriumSettings qs = event_qp_settings(cm, d, s, load);
  const Eigen::Index ng = d.blocks.generators(), ns = static_cast<Eigen::Index>(qs.stops.size());
  if (d.prev_y.size() && ng >= d.prev_ng) {
    qs.start = Eigen::VectorXd::Zero(ng + ns);  // (tensions are fixed: no columns)
    qs.start.head(d.prev_ng) = d.prev_y.head(d.prev_ng);
    for (Eigen::Index k = 0; k < ns; ++k)
      for (std::size_t j = 0; j < d.prev_stops.size(); ++j)
        if (d.prev_stops[j] == qs.stops[static_cast<std::size_t>(k)])
          qs.start[ng + k] = d.prev_y[d.prev_ng + static_cast<Eigen::Index>(j)];
  }
  analysis::EquilibriumResult e = analysis::analyze_equilibrium(cm.hand_model, d.blocks, qs);
  if (e.y.size() == ng + ns && e.y.allFinite()) {
    d.prev_y = e.y;
    d.prev_ng = ng;
    d.prev_stops = qs.stops;
  }
  return e;
}

// Registers a touch on link l (nearest points p): its contacts (the corners
// of the contact region, or the one point), the joints up to the palm
// stopped, the event's QP. Returns false when Algorithm 2 gives up.
bool touch(const ClosingModel &cm, const ClosingObject &ob, ClosingData &d, int l, const geometry::Proximity &p, double s) {
  const ClosingSettings &st = cm.settings;
  const auto li = static_cast<std::size_t>(l);
  d.touching[li] = 1;
  const Eigen::Vector3d nrm = contact_normal(p, ob.mesh, ob.pose);
  const Eigen::Isometry3d inv = d.poses[li].inverse();
  std::vector<Eigen::Vector3d> points{p.point_a};
  if (st.contact_patches) {
    geometry::PatchSettings ps;
    ps.band = 2 * st.contact_tolerance;
    points = geometry::contact_patch(cm.hand.links[li], d.poses[li], ob.mesh, ob.pose, p, nrm, ps);
  }
  for (const Eigen::Vector3d &x : points) {
    pool::Contact c;
    c.link = l;
    c.position = inv * x;
    c.normal = (inv.linear() * nrm).normalized();
    c.friction = st.friction;
    c.model = cm.contact_model;
    c.torsion = cm.contact_model == model::ContactModel::soft ? st.torsion : 0.0;
    d.grasp.contacts.push_back(c);
  }
  for (const int dof : cm.link_dofs[li]) {
    d.fixed[static_cast<std::size_t>(dof)] = 1;
    d.result.stopped[static_cast<std::size_t>(dof)] = 1;
  }
  const analysis::EquilibriumResult e = solve_event(cm, d, s, st.qp.external_wrench);
  d.result.events.push_back({s, l, p.point_a, nrm, e.status, e.status == analysis::GraspStatus::slip ? kNaN : e.unbalanced});
  if (e.status == analysis::GraspStatus::solver_failure)
    return end_with(d, ClosingStatus::solver_failure, "QP at a contact event: " + e.message);
  if (e.status == analysis::GraspStatus::slip) {
    if (st.hold_object) return true;
    d.result.status = ClosingStatus::closing_slip;
    return false;
  }
  d.result.max_unbalance = std::max(d.result.max_unbalance, e.unbalanced);
  if (e.unbalanced > st.unbalance_limit * cm.force && !st.hold_object) {
    d.result.status = ClosingStatus::closing_unbalanced;
    return false;
  }
  return true;
}

// Where the closing stands at actuation s, into the result: posture,
// contacts, which joints stopped and how, the joints on a limit, the
// smallest link-object distance.
void end_state(const ClosingModel &cm, const ClosingObject &ob, ClosingData &d, double s) {
  const model::HandModel &m = cm.hand_model;
  ClosingResult &res = d.result;
  res.q = d.q;
  res.contacts = d.grasp.contacts;
  res.actuation = s;
  for (int i = 0; i < m.dofs(); ++i)
    if (!d.fixed[static_cast<std::size_t>(i)] && d.limit[static_cast<std::size_t>(i)] != 0)
      res.stopped[static_cast<std::size_t>(i)] = 2;
  res.stops.clear();
  for (int i = 0; i < m.dofs(); ++i)
    if (const int side = limit_side(m, i, d.q[i])) res.stops.emplace_back(i, side);
  // The least link-object distance. A link whose gap is a measured distance
  // was measured at these poses (every step that moves it clears `exact`):
  // it is not queried again. The others, least gap first: one whose gap (a
  // lower bound) lies beyond the least distance so far, or that the
  // object's tree shows farther than it (geometry::farther_than), cannot
  // hold the least distance and is not measured. The same least distance,
  // bit for bit, from fewer queries.
  double least = std::numeric_limits<double>::infinity();
  std::vector<int> others;
  for (std::size_t l = 0; l < m.links.size(); ++l)
    if (!cm.hand.links[l].empty()) {
      if (d.exact[l])
        least = std::min(least, d.last[l].distance);
      else
        others.push_back(static_cast<int>(l));
    }
  std::stable_sort(others.begin(), others.end(),
                   [&](int a, int b) { return d.gap[static_cast<std::size_t>(a)] < d.gap[static_cast<std::size_t>(b)]; });
  for (const int l : others) {
    const auto li = static_cast<std::size_t>(l);
    if (least < std::numeric_limits<double>::infinity()) {
      // (A gap not yet set is +infinity, no bound; the margin is beyond any rounding of one.)
      if (std::isfinite(d.gap[li]) && d.gap[li] > least + (least * 1e-9 + 1e-12)) continue;
      if (geometry::farther_than(cm.hand.links[li], d.poses[li], ob.mesh, ob.pose, least)) continue;
    }
    least = std::min(least, query(cm, ob, d, l).distance);
  }
  res.min_distance = least;
}

// The start: nothing may intersect; anything within the tolerance touches.
// A link that cannot move (the palm) touches at once; a moving link within
// the tolerance touches only when its motion presses into the object
// (decided at its first step, detect_contacts).
bool initial_contacts(const ClosingModel &cm, const ClosingObject &ob, ClosingData &d) {
  const model::HandModel &m = cm.hand_model;
  const std::size_t nl = m.links.size();
  for (std::size_t l = 0; l < nl; ++l) {
    if (cm.hand.links[l].empty()) continue;
    if (query(cm, ob, d, static_cast<int>(l)).colliding)
      return end_with(d, ClosingStatus::initial_collision, "link '" + m.links[l].name + "' intersects the object at the start");
  }
  for (std::size_t l = 0; l < nl; ++l)
    if (!cm.hand.links[l].empty() && cm.link_dofs[l].empty() && d.gap[l] <= cm.settings.contact_tolerance) {
      if (!touch(cm, ob, d, static_cast<int>(l), d.last[l], 0.0)) {
        end_state(cm, ob, d, 0.0);
        return false;
      }
    }
  return true;
}

void record_step(const ClosingModel &cm, ClosingData &d) {
  if (cm.settings.trace) d.result.trace.push_back({d.s, d.q, static_cast<int>(d.grasp.contacts.size())});
}

// Link l, within the tolerance at p, leaves the object this step (and the
// step goes on) when its nearest point moves away along the normal and the
// distance after the step is no smaller: the distance of convex pieces along
// such a path does not dip in between, so nothing passes through.
bool leaves_contact(const ClosingModel &cm, const ClosingObject &ob, ClosingData &d, int l, const geometry::Proximity &p,
                    bool &have_next_poses) {
  const auto li = static_cast<std::size_t>(l);
  if (!have_next_poses) model::forward_kinematics(cm.hand_model, d.qn, d.next_poses), have_next_poses = true;
  const Eigen::Vector3d moved = d.next_poses[li] * (d.poses[li].inverse() * p.point_a);
  const bool away = (moved - p.point_a).dot(contact_normal(p, ob.mesh, ob.pose)) < 0;
  if (!away) return false;
  ++d.result.distance_queries;
  const geometry::Proximity pn = geometry::proximity(cm.hand.links[li], d.next_poses[li], ob.mesh, ob.pose, d.hint[li]);
  if (pn.colliding || pn.distance < p.distance) return false;
  d.leaving[li] = 1;
  d.next_last[li] = pn;
  return true;
}

// What the links make of a trial step of joint motions |dq|.
struct Detection {
  bool ended = false;    // the closing ended (the result says why)
  bool touched = false;  // a link touched: the step is not taken, the ramp goes on from the same level
  double shrink = 1.0;   // < 1: a link could come closer than half the tolerance; retry with ds times this
};

// Conservative advancement: the step may not bring any moving link closer
// than half the tolerance to the object; a link already within the
// tolerance touches, unless it leaves.
Detection detect_contacts(const ClosingModel &cm, const ClosingObject &ob, ClosingData &d, const Eigen::VectorXd &dq) {
  const double half = 0.5 * cm.settings.contact_tolerance;
  Detection out;
  bool have_next_poses = false;
  std::fill(d.leaving.begin(), d.leaving.end(), 0);
  for (int l = 0; l < static_cast<int>(cm.hand_model.links.size()) && !out.touched; ++l) {
    const auto li = static_cast<std::size_t>(l);
    if (cm.hand.links[li].empty() || d.touching[li]) continue;
    const double bound = motion_bound(cm, l, dq);
    if (bound <= 0 || bound <= d.gap[li] - half) continue;
    geometry::Proximity p;
    if (!d.exact[li]) {
      p = query(cm, ob, d, l);
      if (p.colliding) {
        end_state(cm, ob, d, d.s);
        out.ended = !end_with(d, ClosingStatus::solver_failure,
                              "link '" + cm.hand_model.links[li].name + "' entered the object (advancement bound violated)");
        return out;
      }
    } else {
      p = d.last[li];
    }
    if (d.gap[li] <= cm.settings.contact_tolerance) {
      if (leaves_contact(cm, ob, d, l, p, have_next_poses)) continue;
      out.touched = true;
      if (!touch(cm, ob, d, l, p, d.s)) {
        end_state(cm, ob, d, d.s);
        out.ended = true;
        return out;
      }
      continue;
    }
    if (bound <= d.gap[li] - half) continue;
    out.shrink = std::min(out.shrink, std::max(0.05, 0.95 * (d.gap[li] - half) / bound));
  }
  return out;
}

// Takes the trial step to actuation sn: the gaps shrink by the motion bound
// (or become the distance measured at the new posture, for a leaving link).
void accept_step(const ClosingModel &cm, ClosingData &d, const Eigen::VectorXd &dq, double sn) {
  for (std::size_t l = 0; l < cm.hand_model.links.size(); ++l) {
    if (d.leaving[l]) {  // measured at the new posture
      d.last[l] = d.next_last[l];
      d.gap[l] = d.last[l].distance;
      d.exact[l] = 1;
      continue;
    }
    const double bound = motion_bound(cm, static_cast<int>(l), dq);
    if (bound > 0) d.gap[l] -= bound, d.exact[l] = 0;
  }
  d.q = d.qn;
  d.limit = d.limit_n;
  d.s = sn;
  model::forward_kinematics(cm.hand_model, d.q, d.poses);
  record_step(cm, d);
  d.ds *= 2;
}

// One step of the ramp: the free joints' equilibrium at a higher actuation,
// with the step halved until Newton converges, shrunk until no joint moves
// more than max_joint_step and no link more than its gap allows. Returns
// false when the closing ended.
bool advance_one_step(const ClosingModel &cm, const ClosingObject &ob, ClosingData &d) {
  const ClosingSettings &st = cm.settings;
  d.ds = std::min(d.ds, 1.0 - d.s);
  for (;;) {
    if (d.ds < 1e-15) {
      end_state(cm, ob, d, d.s);
      return end_with(d, ClosingStatus::solver_failure, "actuation step underflow: the posture cannot advance");
    }
    const double sn = d.s + d.ds >= 1.0 - 1e-15 ? 1.0 : d.s + d.ds;
    d.qn = d.q;
    if (!free_equilibrium(cm.hand_model, cm.act, sn, d.fixed, d.qn, st.max_newton_iterations, &d.limit_n, d.newton)) {
      d.ds *= 0.5;
      continue;
    }
    const Eigen::VectorXd dq = (d.qn - d.q).cwiseAbs();
    if (dq.maxCoeff() > st.max_joint_step) {
      d.ds *= std::max(0.1, 0.9 * st.max_joint_step / dq.maxCoeff());
      continue;
    }
    const Detection c = detect_contacts(cm, ob, d, dq);
    if (c.ended) return false;
    if (c.touched) return true;
    if (c.shrink < 1.0) {
      d.ds *= c.shrink;
      continue;
    }
    accept_step(cm, d, dq, sn);
    return true;
  }
}

// The ramp of Algorithm 2, until every joint has stopped or the actuation
// reaches its level. Returns false when the closing ended on the way.
bool advance_free_joints(const ClosingModel &cm, const ClosingObject &ob, ClosingData &d) {
  const int n = cm.hand_model.dofs();
  record_step(cm, d);
  while (d.s < 1.0) {
    bool any_free = false;
    for (int i = 0; i < n; ++i) any_free |= !d.fixed[static_cast<std::size_t>(i)] && d.limit[static_cast<std::size_t>(i)] == 0;
    if (!any_free) break;
    if (++d.result.steps > cm.settings.max_steps) {
      end_state(cm, ob, d, d.s);
      return end_with(d, ClosingStatus::step_limit, "closing took more than max_steps advancement steps");
    }
    if (!advance_one_step(cm, ob, d)) return false;
  }
  return true;
}

// The external wrench of `load` about the object's origin, base frame.
Eigen::Matrix<double, 6, 1> load_wrench(const ClosingObject &ob, const ObjectLoad &l) {
  Eigen::Matrix<double, 6, 1> w;
  w << l.force, (ob.pose * l.point - ob.origin).cross(l.force);
  return w;
}

// The grasp: actuation set to the design's level with the posture frozen;
// then the loaded QPs and the load capacities.
void final_equilibrium(const ClosingModel &cm, const ClosingObject &ob, ClosingData &d) {
  const ClosingSettings &st = cm.settings;
  ClosingResult &res = d.result;
  d.grasp.q = d.q;
  d.grasp.stops = res.stops;
  blocks::build_grasp_blocks(cm.hand_model, cm.act, d.grasp, st.friction_edges, d.blocks);
  // No warm start: the optimal forces of these degenerate QPs are not unique
  // and the verdict compares the residual with their sum; solved from the
  // same start as a pool's analysis solves it, the verdict is the same.
  // One QP for it and the loaded ones below (only the objective's
  // right-hand side moves). Formed before analyze_equilibrium's checks,
  // which is safe here: every joint is balanced and the stops are read
  // from the posture, so no row or column index is out of range.
  const analysis::EquilibriumSettings unloaded = final_qp_settings(cm, d, st.qp.external_wrench);
  solvers::LsqProblem p = analysis::equilibrium_problem(cm.hand_model, d.blocks, unloaded);
  // What the active set derives from the QP's matrices, once for its solves.
  solvers::ActiveSetReuse reuse;
  res.final_qp = analysis::analyze_equilibrium(cm.hand_model, d.blocks, unloaded, p, &reuse);
  const analysis::EquilibriumResult &e = res.final_qp;
  res.final_unbalance = e.status == analysis::GraspStatus::slip ? kNaN : e.unbalanced;
  // The loaded QPs: the final grasp's blocks (just built above, at the
  // same posture) with another external wrench, warm-started from its
  // optimum.
  if (e.status == analysis::GraspStatus::stable || e.status == analysis::GraspStatus::unbalanced)
    for (const ObjectLoad &l : st.loads) {
      analysis::EquilibriumSettings qs = final_qp_settings(cm, d, load_wrench(ob, l));
      qs.start = e.y;  // same constraints: the unloaded optimum is feasible
      analysis::set_external_wrench(cm.hand_model, qs.external_wrench, p);
      res.load_qp.push_back(analysis::analyze_equilibrium(cm.hand_model, d.blocks, qs, p, &reuse));
    }
  if (e.status == analysis::GraspStatus::stable && !st.capacity_loads.empty()) {
    analysis::EquilibriumSettings qs = unloaded;
    qs.start = e.y;
    for (const ObjectLoad &l : st.capacity_loads) {
      // A load whose wrench is the capacity's first (once the load) to the
      // bit: its QP (same settings, same start) is that first solve.
      const Eigen::Matrix<double, 6, 1> w = load_wrench(ob, l), once = st.qp.external_wrench + 1.0 * w;
      const analysis::EquilibriumResult *at_one = nullptr;
      for (std::size_t k = 0; k < st.loads.size() && k < res.load_qp.size() && !at_one; ++k) {
        const Eigen::Matrix<double, 6, 1> wk = load_wrench(ob, st.loads[k]);
        if (std::memcmp(wk.data(), once.data(), sizeof(double) * 6) == 0) at_one = &res.load_qp[k];
      }
      res.load_capacity.push_back(analysis::load_capacity(cm.hand_model, d.blocks, qs, w, st.capacity_limit,
                                                          st.capacity_tolerance, at_one, &reuse));
    }
  }
}

// The GWS epsilon of the final contacts (with the GWS's own cone edges):
// a 6-D hull, most of a closing's cost.
quality::GwsQuality final_epsilon(const ClosingModel &cm, ClosingData &d) {
  const ClosingSettings &st = cm.settings;
  if (st.gws_friction_edges != st.friction_edges)
    blocks::build_grasp_blocks(cm.hand_model, cm.act, d.grasp, st.gws_friction_edges, d.blocks);
  return quality::grasp_epsilon(cm.hand_model, d.grasp, d.blocks);
}

// The verdict from the final QP; epsilon only prunes balanced grasps (and is
// taken for the others only on request).
void prune_by_epsilon(const ClosingModel &cm, ClosingData &d) {
  ClosingResult &res = d.result;
  const analysis::EquilibriumResult &e = res.final_qp;
  res.epsilon = kNaN;
  switch (e.status) {
    case analysis::GraspStatus::slip:
      end_with(d, ClosingStatus::slip, "");
      return;
    case analysis::GraspStatus::unbalanced:
      if (cm.settings.epsilon_when_unbalanced) res.epsilon = final_epsilon(cm, d).epsilon;
      end_with(d, ClosingStatus::unbalanced, "");
      return;
    case analysis::GraspStatus::solver_failure:
      end_with(d, ClosingStatus::solver_failure, "final QP: " + e.message);
      return;
    case analysis::GraspStatus::stable:
      break;
  }
  const quality::GwsQuality gq = final_epsilon(cm, d);  // only epsilon prunes
  res.epsilon = gq.epsilon;
  if (gq.epsilon < cm.settings.min_epsilon)
    end_with(d, ClosingStatus::low_epsilon, gq.message);
  else
    end_with(d, ClosingStatus::stable, "");
}

// Runs the phases in order; false when one of them ended the closing.
bool run_phases(const ClosingModel &cm, const ClosingObject &ob, ClosingData &d) {
  if (!cm.invalid.empty()) return end_with(d, ClosingStatus::solver_failure, cm.invalid);
  if (!start_posture(cm, ob, d) || !initial_contacts(cm, ob, d) || !advance_free_joints(cm, ob, d)) return false;
  end_state(cm, ob, d, d.s);
  if (d.grasp.contacts.empty()) return end_with(d, ClosingStatus::no_contact, "the hand closed without touching the object");
  final_equilibrium(cm, ob, d);
  prune_by_epsilon(cm, d);
  return true;
}

}  // namespace

ClosingResult simulate_closing(const ClosingModel &cm, const ClosingObject &object, ClosingData &d) {
  const auto t0 = std::chrono::steady_clock::now();
  d.result = ClosingResult{};
  run_phases(cm, object, d);
  d.result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return std::move(d.result);
}

ClosingResult simulate_closing(const model::HandModel &m, const std::vector<double> &values, const HandGeometry &hand,
                               const geometry::CollisionMesh &object, const Eigen::Isometry3d &object_pose,
                               const Eigen::Vector3d &object_origin, const ClosingSettings &st) {
  const auto t0 = std::chrono::steady_clock::now();
  const ClosingModel cm(m, values, hand, st);
  ClosingData d;
  ClosingResult res = simulate_closing(cm, ClosingObject{object, object_pose, object_origin}, d);
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

}  // namespace eigenhand::sim
