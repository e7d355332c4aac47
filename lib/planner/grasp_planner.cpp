#include "lib/planner/grasp_planner.hpp"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "lib/model/kinematics.hpp"
#include "lib/parallel/parallel_for.hpp"
#include "lib/planner/contact_energy.hpp"

namespace eigenhand::planner {

namespace {

// Distance from point c to the box [lo, hi].
double box_distance(const Eigen::Vector3d& c, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  return (c - c.cwiseMax(lo).cwiseMin(hi)).norm();
}

bool ancestor(const model::HandModel& m, int a, int l) {  // a is an ancestor of link l (or l itself)
  for (int x = l; x >= 0;) {
    if (x == a) return true;
    const int j = m.links[static_cast<std::size_t>(x)].parent_joint;
    x = j < 0 ? -1 : m.joints[static_cast<std::size_t>(j)].parent_link;
  }
  return false;
}

}  // namespace

EigengraspProblem::EigengraspProblem(const model::HandModel& model, const EigengraspFile& eigengrasps,
                                     const sim::HandGeometry& hand, const geometry::Mesh& object,
                                     const PlannerSettings& settings)
    : model_(model),
      space_(eigengrasps.space),
      contacts_(eigengrasps.desired_contacts),
      hand_(hand),
      object_(object),
      settings_(settings) {
  if (!object_.query()) throw std::invalid_argument("planner: the object mesh has no triangles");
  object_nearest_ = geometry::NearestPointTree(object_.mesh());
  object_slabs_ = SlabBound(object_.mesh().vertices);
  if (space_.dofs() != model.dofs()) throw std::invalid_argument("planner: the eigengrasps are for another number of joints");
  if (contacts_.empty())
    throw std::invalid_argument("planner: the eigengrasp file " + eigengrasps.file +
                                " lists no desired_contacts (the contact energy needs them)");
  if (hand.links.size() != model.links.size()) throw std::invalid_argument("planner: hand geometry of another design");
  if (!(settings.gamma > 0) || !(settings.distinct_position >= 0) || !(settings.distinct_angle >= 0) ||
      !(settings.reach_margin >= 0))
    throw std::invalid_argument("planner: gamma must be positive, the distinctness thresholds and margin >= 0");
  const Eigen::Vector3d lo = object_query().lower(), hi = object_query().upper();
  object_size_ = (hi - lo).maxCoeff();
  const std::size_t nl = model.links.size();
  // Reach: the farthest point of any link from the palm origin at the origin posture.
  std::vector<Eigen::Isometry3d> poses;
  model::forward_kinematics(model, space_.origin().cwiseMax(space_.joint_lower()).cwiseMin(space_.joint_upper()), poses);
  link_probe_.assign(nl, Eigen::Vector3d::Zero());
  link_centre_.assign(nl, Eigen::Vector3d::Zero());
  link_radius_.assign(nl, 0.0);
  link_box_.assign(nl, std::nullopt);
  for (std::size_t l = 0; l < nl; ++l) {
    const geometry::CollisionMesh& cm = hand.links[l];
    if (cm.empty()) continue;
    const Eigen::MatrixX3d& v = cm.mesh().vertices;
    link_box_[l] = geometry::box_of(cm.mesh());
    link_probe_[l] = v.colwise().mean().transpose();
    link_centre_[l] = 0.5 * (cm.lower() + cm.upper());
    for (Eigen::Index i = 0; i < v.rows(); ++i) {
      const Eigen::Vector3d p = v.row(i).transpose();
      reach_ = std::max(reach_, (poses[l] * p).norm());
      link_radius_[l] = std::max(link_radius_[l], (p - link_centre_[l]).norm());
    }
  }
  reach_ += settings.reach_margin;
  if (settings.self_collision)
    for (std::size_t a = 0; a < nl; ++a)
      for (std::size_t b = a + 1; b < nl; ++b)
        if (!hand.links[a].empty() && !hand.links[b].empty() && !ancestor(model, static_cast<int>(a), static_cast<int>(b)) &&
            !ancestor(model, static_cast<int>(b), static_cast<int>(a)))
          collision_pairs_.emplace_back(static_cast<int>(a), static_cast<int>(b));
  const int k = space_.size();
  const int np = pose_variables();
  lower_.resize(np + k);
  upper_.resize(np + k);
  if (settings.cone) {
    const ConeSearch& c = *settings.cone;
    if (!(c.approach.norm() > 0) || !c.approach.allFinite() || !(c.max_distance >= 0) || !std::isfinite(c.max_distance) ||
        !(c.max_angle >= 0) || !(c.max_angle <= M_PI))
      throw std::invalid_argument("planner: the cone search needs a nonzero approach direction, max_distance >= 0 and max_angle in [0, pi]");
    cone_axis_ = c.approach.normalized();
    cone_e1_ = cone_axis_.unitOrthogonal();
    cone_e2_ = cone_axis_.cross(cone_e1_);
    lower_.head<3>() << 0.0, 0.0, -M_PI;
    upper_.head<3>() << c.max_distance, c.max_angle, M_PI;
  } else {
    lower_.head<3>() = lo - Eigen::Vector3d::Constant(reach_);
    upper_.head<3>() = hi + Eigen::Vector3d::Constant(reach_);
    lower_.segment<3>(3).setConstant(-M_PI);
    upper_.segment<3>(3).setConstant(M_PI);
  }
  lower_.tail(k) = space_.amplitude_min();
  upper_.tail(k) = space_.amplitude_max();
}

Eigen::Isometry3d EigengraspProblem::hand_in_object(const Eigen::VectorXd& x) const {
  if (settings_.cone) {
    const double distance = x[0], theta = x[1], phi = x[2];
    const Eigen::Matrix3d r =
        Eigen::AngleAxisd(theta, std::cos(phi) * cone_e1_ + std::sin(phi) * cone_e2_).toRotationMatrix();
    Eigen::Isometry3d move = Eigen::Isometry3d::Identity();
    move.linear() = r;
    move.translation() = distance * (r * cone_axis_);
    return wrist_ * move;
  }
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  const Eigen::Vector3d r = x.segment<3>(3);
  const double angle = r.norm();
  if (angle > 0) t.linear() = Eigen::AngleAxisd(angle, r / angle).toRotationMatrix();
  t.translation() = x.head<3>();
  return t;
}

Eigen::VectorXd EigengraspProblem::posture(const Eigen::VectorXd& x) const {
  return space_.posture_unclamped(x.tail(space_.size()));  // the pose variables come first, 6 or 3
}

bool EigengraspProblem::legal(const Eigen::VectorXd& x, std::vector<Eigen::Isometry3d>& in_object) const {
  const Eigen::VectorXd q = posture(x);
  if (!space_.within_joint_limits(q)) return false;
  const Eigen::Isometry3d t = hand_in_object(x);
  const Eigen::Vector3d lo = object_query().lower(), hi = object_query().upper();
  const std::size_t nl = model_.links.size();
  in_object.resize(nl);
  // Collision queries are the cost of an illegal state, each behind a
  // bounding-sphere test: a link whose sphere misses the object's box can
  // neither touch the object nor lie inside it.
  const auto clear_of_object = [&](std::size_t l, const Eigen::Isometry3d& tl) {
    const geometry::CollisionMesh& cm = hand_.links[l];
    if (cm.empty() || box_distance(tl * link_centre_[l], lo, hi) > link_radius_[l]) return true;
    const std::optional<geometry::OrientedBox>& box = link_box_[l];
    if (box ? object_query().touches_box(geometry::transformed(*box, tl))
            : geometry::collides(cm, tl, object_, Eigen::Isometry3d::Identity()))
      return false;
    const Eigen::Vector3d probe = tl * link_probe_[l];
    return !(box_distance(probe, lo, hi) == 0.0 && object_query().inside(probe));
  };
  // The palm (the root link, at the base frame whatever the posture) first:
  // most illegal states are a palm in the object, found without kinematics.
  // (Its pose as the loop below would compute it, t times the identity.)
  static const Eigen::Isometry3d identity = Eigen::Isometry3d::Identity();
  in_object[0] = t * identity;
  if (!clear_of_object(0, in_object[0])) return false;
  thread_local std::vector<Eigen::Isometry3d> poses;
  model::forward_kinematics(model_, q, poses);
  for (std::size_t l = 1; l < nl; ++l)
    if (!clear_of_object(l, in_object[l] = t * poses[l])) return false;
  // Self-collision, behind the links' bounding spheres (centres in the base frame, once per link).
  thread_local std::vector<Eigen::Vector3d> centre;
  centre.resize(nl);
  if (!collision_pairs_.empty())
    for (std::size_t l = 0; l < nl; ++l) centre[l] = poses[l] * link_centre_[l];
  for (const auto& [a, b] : collision_pairs_) {
    const auto ia = static_cast<std::size_t>(a), ib = static_cast<std::size_t>(b);
    if ((centre[ia] - centre[ib]).norm() > link_radius_[ia] + link_radius_[ib]) continue;
    const std::optional<geometry::OrientedBox>&ba = link_box_[ia], &bb = link_box_[ib];
    if (ba && bb ? geometry::overlaps(geometry::transformed(*ba, poses[ia]), geometry::transformed(*bb, poses[ib]))
                 : geometry::collides(hand_.links[ia], poses[ia], hand_.links[ib], poses[ib]))
      return false;
  }
  return true;
}

double EigengraspProblem::quality_upper_bound(const std::vector<Eigen::Isometry3d>& in_object) const {
  const Eigen::Vector3d lo = object_query().lower(), hi = object_query().upper();
  double bound = 0.0;
  for (const DesiredContact& c : contacts_) {
    const Eigen::Isometry3d& tl = in_object[static_cast<std::size_t>(c.link)];
    const Eigen::Vector3d p = tl * c.position;
    bound += 1.0 - contact_delta_lower_bound(p, tl.linear() * c.normal, lo, hi, settings_.gamma, object_slabs_.distance(p));
  }
  return bound + 1e-9 * (1.0 + std::abs(bound));  // over the sums' rounding
}

double EigengraspProblem::quality_of(const std::vector<Eigen::Isometry3d>& in_object) const {
  const Eigen::Vector3d lo = object_query().lower(), hi = object_query().upper();
  // Each desired contact's last nearest triangle starts its next search (the
  // answer does not depend on it).
  thread_local std::vector<int> hints;
  hints.resize(contacts_.size(), -1);
  const bool potential = settings_.energy == PlannerEnergy::potential_quality;
  thread_local std::vector<PotentialContact> pcs;
  pcs.clear();
  double total = 0.0;
  for (std::size_t i = 0; i < contacts_.size(); ++i) {
    const DesiredContact& c = contacts_[i];
    const Eigen::Isometry3d& tl = in_object[static_cast<std::size_t>(c.link)];
    const Eigen::Vector3d p = tl * c.position, n = tl.linear() * c.normal;
    Eigen::Vector3d nearest;
    object_nearest_.nearest(p, &nearest, &hints[i], hints[i]);
    const double delta = contact_delta(nearest - p, n, settings_.gamma);
    total += 1.0 - delta;
    if (potential) pcs.push_back(PotentialContact{p, n, delta});
  }
  if (!potential) return total;
  return potential_quality(pcs, 0.5 * (lo + hi), settings_.potential).epsilon;
}

std::optional<double> EigengraspProblem::quality(const Eigen::VectorXd& x) const {
  thread_local std::vector<Eigen::Isometry3d> in_object;
  if (!legal(x, in_object)) return std::nullopt;
  return quality_of(in_object);
}

std::optional<double> EigengraspProblem::quality_bound(const Eigen::VectorXd& x) const {
  if (settings_.energy != PlannerEnergy::contact_distance) return quality(x);
  thread_local std::vector<Eigen::Isometry3d> in_object;
  if (!legal(x, in_object)) return std::nullopt;
  return quality_upper_bound(in_object);
}

std::optional<EnergyValue> EigengraspProblem::bounded_energy(const Eigen::VectorXd& x,
                                                             const std::function<bool(double)>& needed) const {
  thread_local std::vector<Eigen::Isometry3d> in_object;
  if (!legal(x, in_object)) return std::nullopt;
  // The potential quality (5.1) has no cheap bound: always computed.
  if (settings_.energy == PlannerEnergy::contact_distance) {
    const double lower = -quality_upper_bound(in_object);
    if (!needed(lower)) return EnergyValue{lower, false};
  }
  return EnergyValue{-quality_of(in_object), true};
}

const char* to_string(PlannerEnergy e) {
  switch (e) {
    case PlannerEnergy::contact_distance: return "contact-distance";
    case PlannerEnergy::potential_quality: return "potential-quality";
  }
  return "?";
}

bool EigengraspProblem::distinct(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const {
  const Eigen::Isometry3d ta = hand_in_object(a), tb = hand_in_object(b);
  if ((ta.translation() - tb.translation()).norm() > settings_.distinct_position * object_size_) return true;
  const Eigen::Matrix3d ra = ta.linear(), rb = tb.linear();
  return Eigen::AngleAxisd(ra.transpose() * rb).angle() > settings_.distinct_angle;
}

AnnealProblem EigengraspProblem::annealing_problem() const {
  AnnealProblem p;
  p.lower = lower_;
  p.upper = upper_;
  p.energy = [this](const Eigen::VectorXd& x) -> std::optional<double> {
    const auto q = quality(x);
    if (!q) return std::nullopt;
    return -*q;
  };
  p.bounded_energy = [this](const Eigen::VectorXd& x, const std::function<bool(double)>& needed) {
    return bounded_energy(x, needed);
  };
  p.distinct = [this](const Eigen::VectorXd& a, const Eigen::VectorXd& b) { return distinct(a, b); };
  return p;
}

PlannedGrasp close_pregrasp(const model::HandModel& model, const sim::HandGeometry& hand,
                            const geometry::CollisionMesh& object, const Eigen::Isometry3d& hand_in_object,
                            const Eigen::VectorXd& q, const sim::ClosingSettings& closing) {
  PlannedGrasp g;
  g.hand_in_object = hand_in_object;
  g.pregrasp = q;
  model::HandModel pre = model;  // springs at rest in the pre-grasp posture
  for (int d = 0; d < model.dofs(); ++d) pre.springs[static_cast<std::size_t>(d)].rest = model::LinearExpr::number(q[d]);
  const Eigen::Isometry3d object_pose = hand_in_object.inverse();
  const geometry::Mesh& om = object.mesh();
  const Eigen::Vector3d lo = om.vertices.colwise().minCoeff().transpose(), hi = om.vertices.colwise().maxCoeff().transpose();
  const Eigen::Vector3d origin = object_pose * (0.5 * (lo + hi));
  g.closing = sim::simulate_closing(pre, model.parameter_values(), hand, object, object_pose, origin, closing);
  g.grasp.q = g.closing.q;
  g.grasp.object_origin = origin;
  g.grasp.contacts = g.closing.contacts;
  g.grasp.stops = g.closing.stops;
  // Contacts from a closing that ended early (closing_slip, closing_unbalanced)
  // are where the fingers stopped; they count like any other. A closing that
  // failed (solver, step limit) or never started gives none.
  const sim::ClosingStatus s = g.closing.status;
  const bool usable = s != sim::ClosingStatus::initial_collision && s != sim::ClosingStatus::no_contact &&
                      s != sim::ClosingStatus::solver_failure && s != sim::ClosingStatus::step_limit;
  if (!g.closing.contacts.empty() && g.closing.q.size() == model.dofs()) {
    std::vector<Eigen::Isometry3d> poses;
    model::forward_kinematics(model, g.closing.q, poses);
    std::vector<quality::GwsContact> gc;
    for (const pool::Contact& c : g.closing.contacts) {
      const Eigen::Isometry3d& tl = poses[static_cast<std::size_t>(c.link)];
      gc.push_back(quality::GwsContact{tl * c.position, tl.linear() * c.normal, c.friction, c.model, c.torsion});
    }
    g.gws = quality::gws_epsilon(quality::gws_wrenches(gc, origin, closing.friction_edges, model.length_scale));
    g.form_closed = usable && g.gws.form_closed();
  }
  return g;
}

PlanResult plan_grasps(const model::HandModel& model, const EigengraspFile& eigengrasps, const sim::HandGeometry& hand,
                       const geometry::Mesh& object, const std::string& object_name, const PlannerSettings& settings,
                       const sim::ClosingSettings& closing, int threads) {
  const EigengraspProblem problem(model, eigengrasps, hand, object, settings);
  PlanResult r;
  const auto t0 = std::chrono::steady_clock::now();
  r.annealing = Annealer(problem.annealing_problem(), settings.annealing).run();
  const auto t1 = std::chrono::steady_clock::now();
  r.anneal_seconds = std::chrono::duration<double>(t1 - t0).count();
  const std::size_t n = r.annealing.best.size();
  r.grasps.resize(n);
  parallel::parallel_for(n, threads, [&](std::size_t i, int) {
    const BestState& b = r.annealing.best[i];
    PlannedGrasp g = close_pregrasp(model, hand, problem.object_collision(), problem.hand_in_object(b.x),
                                    problem.posture(b.x), closing);
    g.rank = static_cast<int>(i);
    g.state = b.x;
    g.amplitudes = b.x.tail(eigengrasps.space.size());
    g.quality = -b.energy;
    g.grasp.id = object_name + "-plan-s" + std::to_string(settings.annealing.seed) + "-" + std::to_string(i);
    g.grasp.object = object_name;
    r.grasps[i] = std::move(g);
  });
  r.closing_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  for (const PlannedGrasp& g : r.grasps) r.form_closed += g.form_closed;
  return r;
}

}  // namespace eigenhand::planner
