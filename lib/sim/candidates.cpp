#include "lib/sim/candidates.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>
#include <stdexcept>

#include "lib/io/fnv1a.hpp"
#include "lib/parallel/parallel_for.hpp"
#include "lib/model/kinematics.hpp"

namespace eigenhand::sim {
namespace {

double halton(int i, int base) {
  double f = 1, r = 0;
  for (; i > 0; i /= base) {
    f /= base;
    r += f * (i % base);
  }
  return r;
}

Eigen::Vector3d snap_to_axis(const Eigen::Vector3d& v) {
  Eigen::Index k;
  v.cwiseAbs().maxCoeff(&k);
  Eigen::Vector3d a = Eigen::Vector3d::Zero();
  a[k] = v[k] >= 0 ? 1.0 : -1.0;
  return a;
}


// A lower bound on the distance between link a at pose_a and object b at
// pose_b (common frame): the gap between b's axis-aligned bounds and a's
// bounds placed in b's frame (the box about them along b's axes), less a
// margin far above their rounding.
double bounds_gap(const geometry::CollisionMesh& a, const Eigen::Isometry3d& pose_a, const geometry::CollisionMesh& b,
                  const Eigen::Isometry3d& pose_b) {
  const Eigen::Isometry3d a_in_b = pose_b.inverse() * pose_a;
  const Eigen::Vector3d c = a_in_b * (0.5 * (a.lower() + a.upper())),
                        h = a_in_b.linear().cwiseAbs() * (0.5 * (a.upper() - a.lower()));
  return (b.lower() - (c + h)).cwiseMax((c - h) - b.upper()).cwiseMax(0.0).norm() - 1e-12;
}

}  // namespace

std::vector<Eigen::Isometry3d> rest_poses(const model::HandModel& m, const std::vector<double>& values) {
  const model::ResolvedActuation act = model::resolve_actuation(m, values);
  Eigen::VectorXd q = act.rest;
  for (int i = 0; i < m.dofs(); ++i) {
    const model::Joint& j = m.joints[static_cast<std::size_t>(m.dof_joints[static_cast<std::size_t>(i)])];
    q[i] = std::clamp(q[i], j.lower, j.upper);
  }
  std::vector<Eigen::Isometry3d> poses;
  model::forward_kinematics(m, q, poses);
  return poses;
}

bool CandidateSettings::IsValid(std::string* why) const {
  auto bad = [&](const char* w) {
    if (why) *why = w;
    return false;
  };
  if (count < 1) return bad("count must be >= 1");
  if (threads < 1) return bad("threads must be >= 1");
  if (!(margin > 0 && std::isfinite(margin))) return bad("margin must be > 0");
  if (approach && !(approach->allFinite() && approach->norm() > 0)) return bad("approach must be a nonzero vector");
  if (closing_axis && !(closing_axis->allFinite() && closing_axis->norm() > 0))
    return bad("closing axis must be a nonzero vector");
  return closing.IsValid(why);
}

HandAxes infer_hand_axes(const model::HandModel& m, const std::vector<double>& values, const HandGeometry& hand,
                         const CandidateSettings& s) {
  const std::vector<Eigen::Isometry3d> poses = rest_poses(m, values);
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> centres;
  int count = 0;
  for (std::size_t l = 1; l < m.links.size(); ++l) {
    const geometry::Mesh& mesh = hand.links[l].mesh();
    if (mesh.vertex_count() == 0) continue;
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (int i = 0; i < mesh.vertex_count(); ++i) c += poses[l] * Eigen::Vector3d(mesh.vertices.row(i).transpose());
    mean += c;
    count += mesh.vertex_count();
    centres.push_back(c / mesh.vertex_count());
  }
  HandAxes a;
  a.approach = s.approach ? s.approach->normalized()
                          : snap_to_axis(count ? Eigen::Vector3d(mean / count) : Eigen::Vector3d::UnitZ());
  if (s.closing_axis) {
    a.closing = (*s.closing_axis - s.closing_axis->dot(a.approach) * a.approach).normalized();
  } else {
    double best = -1;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d e = Eigen::Vector3d::Unit(k);
      if (std::abs(e.dot(a.approach)) > 0.5) continue;
      double spread = 0;
      for (const auto& c : centres) spread += std::pow(c.dot(e) - mean.dot(e) / std::max(count, 1), 2);
      if (spread > best + 1e-15) best = spread, a.closing = e;
    }
  }
  a.reach = 0;
  for (std::size_t l = 0; l < m.links.size(); ++l) {
    const geometry::Mesh& mesh = hand.links[l].mesh();
    for (int i = 0; i < mesh.vertex_count(); ++i)
      a.reach = std::max(a.reach, (poses[l] * Eigen::Vector3d(mesh.vertices.row(i).transpose())).dot(a.approach));
  }
  return a;
}

std::vector<CandidatePose> candidate_poses(const geometry::Mesh& object, const HandAxes& axes,
                                           const CandidateSettings& s) {
  const Eigen::Vector3d lo = object.vertices.colwise().minCoeff().transpose(),
                        hi = object.vertices.colwise().maxCoeff().transpose();
  const Eigen::Vector3d centre = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
  Eigen::Matrix3d Mh;
  Mh << axes.approach, axes.closing, axes.approach.cross(axes.closing);
  std::vector<CandidatePose> out;
  for (int i = 0; i < s.count; ++i) {
    // 12 groups (3 axes x 2 directions x 2 rolls) in turn; within a group, Halton points.
    CandidatePose c;
    c.index = i;
    const int group = i % 12, k = i / 12 + 1;
    c.axis = group / 4;
    c.sign = (group / 2) % 2 == 0 ? 1 : -1;
    c.roll = group % 2;
    c.u = 2 * halton(k, 2) - 1;
    c.v = 2 * halton(k, 3) - 1;
    const int j = (c.axis + 1) % 3, l = (c.axis + 2) % 3;
    const int ja = std::min(j, l), ka = std::max(j, l);
    const Eigen::Vector3d d = c.sign * Eigen::Vector3d::Unit(c.axis);  // travel direction, object frame
    const Eigen::Vector3d roll = Eigen::Vector3d::Unit(c.roll == 0 ? ja : ka);
    Eigen::Matrix3d Mo;
    Mo << d, roll, d.cross(roll);
    Eigen::Isometry3d hand_in_object = Eigen::Isometry3d::Identity();
    hand_in_object.linear() = Mo * Mh.transpose();
    hand_in_object.translation() = centre - d * (half[c.axis] + axes.reach + s.margin) +
                                   c.u * half[ja] * Eigen::Vector3d::Unit(ja) +
                                   c.v * half[ka] * Eigen::Vector3d::Unit(ka);
    c.object_pose = hand_in_object.inverse();
    out.push_back(c);
  }
  return out;
}

Approach approach_candidate(const model::HandModel& m, const std::vector<double>& values, const HandGeometry& hand,
                            const geometry::CollisionMesh& object, const HandAxes& axes, const CandidatePose& start,
                            const CandidateSettings& s) {
  Approach r;
  const std::vector<Eigen::Isometry3d> poses = rest_poses(m, values);
  const geometry::Mesh& om = object.mesh();
  const Eigen::Vector3d lo = om.vertices.colwise().minCoeff().transpose(),
                        hi = om.vertices.colwise().maxCoeff().transpose();
  const double tol = s.closing.contact_tolerance;
  // Travel limit: past the far side of the box plus the hand's reach.
  const double limit = 2 * (0.5 * (hi - lo).norm() + axes.reach + s.margin);
  Eigen::Isometry3d pose = start.object_pose;
  // The hand moves by t along its approach axis: in the hand frame the object
  // moves by -t. Each link keeps a lower bound on its distance (a move by t
  // brings nothing closer than t), and only links whose bound is the
  // smallest are measured again, until the smallest bound is exact.
  const std::size_t nl = m.links.size();
  std::vector<double> bound(nl, std::numeric_limits<double>::infinity());
  std::vector<char> exact(nl, 0);
  std::vector<int> hint(nl, -1);  // each link's last nearest triangle: the next query's first bound
  for (std::size_t l = 0; l < nl; ++l)
    if (!hand.links[l].empty()) {
      if (s.approach_bounds) {
        bound[l] = bounds_gap(hand.links[l], poses[l], object, pose);
        continue;
      }
      const geometry::Proximity p = geometry::proximity(hand.links[l], poses[l], object, pose);
      ++r.distance_queries;
      bound[l] = p.colliding ? -1.0 : p.distance;
      exact[l] = 1;
      hint[l] = p.triangle_b;
    }
  for (int it = 0; it < 1000; ++it) {
    double dmin = std::numeric_limits<double>::infinity();
    std::size_t first = 0;
    for (;;) {
      std::size_t l = nl;
      for (std::size_t k = 0; k < nl; ++k)
        if (!hand.links[k].empty() && (l == nl || bound[k] < bound[l])) l = k;
      if (l == nl || exact[l]) {
        if (l < nl) dmin = bound[l], first = l;
        break;
      }
      if (s.approach_bounds) {
        // Only the least distance (and the first link at it) matters: a link
        // provably farther than one measured already gets a bound just above
        // that distance instead of its own (still a lower bound, and no
        // longer the least), the same step as measuring it. (Not against an
        // intersecting link's -1, which is no distance.)
        double measured = std::numeric_limits<double>::infinity();
        for (std::size_t k = 0; k < nl; ++k)
          if (!hand.links[k].empty() && exact[k]) measured = std::min(measured, bound[k]);
        if (measured >= 0 && measured < std::numeric_limits<double>::infinity() &&
            geometry::farther_than(hand.links[l], poses[l], object, pose, measured)) {
          bound[l] = measured + 0.5 * (std::abs(measured) * 1e-9 + 1e-12);  // (farther_than's margin: within it)
          ++r.farther_checks;
          continue;
        }
      }
      const geometry::Proximity p = geometry::proximity(hand.links[l], poses[l], object, pose, hint[l]);
      ++r.distance_queries;
      bound[l] = p.colliding ? -1.0 : p.distance;
      exact[l] = 1;
      if (!p.colliding) hint[l] = p.triangle_b;
    }
    if (dmin <= 2 * tol) {
      // The palm cannot move: if it is what the object meets, it touches
      // (within the tolerance); a finger link stays just clear so that its
      // contacts come from its own motion.
      if (first == 0 && dmin > 0.75 * tol)
        pose.pretranslate(-(dmin - 0.75 * tol) * axes.approach), r.advance += dmin - 0.75 * tol;
      break;
    }
    const double step = dmin - 1.5 * tol;
    if (r.advance + step > limit) {
      r.miss = true;
      break;
    }
    r.advance += step;
    pose.pretranslate(-step * axes.approach);
    for (std::size_t l = 0; l < nl; ++l)
      if (!hand.links[l].empty()) bound[l] -= step, exact[l] = 0;
  }
  r.object_pose = pose;
  r.object_origin = pose * (0.5 * (lo + hi));
  return r;
}

std::uint64_t approach_fingerprint(const model::HandModel& m, const std::vector<double>& values,
                                   const HandGeometry& hand, const HandAxes& axes) {
  io::Fnv1a f;
  for (const Eigen::Isometry3d& p : rest_poses(m, values)) f.add(p.matrix().data(), sizeof(double) * 16);
  for (const geometry::CollisionMesh& l : hand.links) {
    const geometry::Mesh& mesh = l.mesh();
    const std::uint64_t nv = static_cast<std::uint64_t>(mesh.vertices.size()),
                        nt = static_cast<std::uint64_t>(mesh.triangles.size());
    f.add(&nv, sizeof nv);
    f.add(mesh.vertices.data(), sizeof(double) * nv);
    f.add(&nt, sizeof nt);
    f.add(mesh.triangles.data(), sizeof(int) * nt);
  }
  f.add(axes.approach.data(), sizeof(double) * 3);
  f.add(axes.closing.data(), sizeof(double) * 3);
  f.add(axes.reach);
  return f.h;
}

namespace {
CandidateResult approached(const CandidatePose& start, const Approach& approach) {
  CandidateResult r;
  r.start = start;
  r.miss = approach.miss;
  r.advance = approach.advance;
  r.object_pose = approach.object_pose;
  r.object_origin = approach.object_origin;
  return r;
}
}  // namespace

CandidateResult close_candidate(const model::HandModel& m, const std::vector<double>& values, const HandGeometry& hand,
                                const geometry::CollisionMesh& object, const CandidatePose& start,
                                const Approach& approach, const CandidateSettings& s) {
  CandidateResult r = approached(start, approach);
  if (!r.miss) r.closing = simulate_closing(m, values, hand, object, r.object_pose, r.object_origin, s.closing);
  return r;
}

CandidateResult close_candidate(const ClosingModel& closing, ClosingData& data, const geometry::CollisionMesh& object,
                                const CandidatePose& start, const Approach& approach) {
  CandidateResult r = approached(start, approach);
  if (!r.miss) r.closing = simulate_closing(closing, ClosingObject{object, r.object_pose, r.object_origin}, data);
  return r;
}

CandidateResult run_candidate(const model::HandModel& m, const std::vector<double>& values, const HandGeometry& hand,
                              const geometry::CollisionMesh& object, const HandAxes& axes, const CandidatePose& start,
                              const CandidateSettings& s) {
  const auto t0 = std::chrono::steady_clock::now();
  CandidateResult r =
      close_candidate(m, values, hand, object, start, approach_candidate(m, values, hand, object, axes, start, s), s);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

bool touched(const CandidateResult& r) { return !r.miss && !r.closing.contacts.empty(); }

std::vector<CandidateResult> run_candidates(const model::HandModel& m, const std::vector<double>& values,
                                            const HandGeometry& hand, const geometry::CollisionMesh& object,
                                            const CandidateSettings& s,
                                            const std::function<void(std::size_t, std::size_t)>& progress,
                                            const std::vector<Approach>* approaches) {
  const HandAxes axes = infer_hand_axes(m, values, hand, s);
  const std::vector<CandidatePose> starts = candidate_poses(object.mesh(), axes, s);
  if (approaches && approaches->size() != starts.size())
    throw std::invalid_argument("run_candidates: one approach per candidate");
  std::vector<CandidateResult> out(starts.size());
  // One closing model for all candidates, one closing workspace per thread.
  const ClosingModel closing(m, values, hand, s.closing);
  std::vector<ClosingData> data(static_cast<std::size_t>(parallel::worker_count(starts.size(), s.threads)));
  parallel::parallel_for(
      starts.size(), s.threads,
      [&](std::size_t i, int worker) {
        const auto t0 = std::chrono::steady_clock::now();
        const Approach a = approaches ? (*approaches)[i] : approach_candidate(m, values, hand, object, axes, starts[i], s);
        out[i] = close_candidate(closing, data[static_cast<std::size_t>(worker)], object, starts[i], a);
        out[i].seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      },
      progress);
  return out;
}

std::vector<Approach> approach_candidates(const model::HandModel& m, const std::vector<double>& values,
                                          const HandGeometry& hand, const geometry::CollisionMesh& object,
                                          const CandidateSettings& s) {
  const HandAxes axes = infer_hand_axes(m, values, hand, s);
  const std::vector<CandidatePose> starts = candidate_poses(object.mesh(), axes, s);
  std::vector<Approach> out(starts.size());
  parallel::parallel_for(
      starts.size(), s.threads,
      [&](std::size_t i, int) {
        const auto t0 = std::chrono::steady_clock::now();
        out[i] = approach_candidate(m, values, hand, object, axes, starts[i], s);
        out[i].seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      },
      {});
  return out;
}

}  // namespace eigenhand::sim
