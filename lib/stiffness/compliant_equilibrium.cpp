#include "lib/stiffness/compliant_equilibrium.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>

#include "lib/model/kinematics.hpp"
#include "lib/model/tendon.hpp"

namespace eigenhand::stiffness {
namespace {

std::vector<int> free_dofs(const CompliantSystem& sys) {
  const int n = sys.model->dofs();
  std::vector<bool> locked(static_cast<std::size_t>(n), false);
  for (int d : sys.load.locked_dofs) locked[static_cast<std::size_t>(d)] = true;
  std::vector<int> out;
  for (int j = 0; j < n; ++j)
    if (!locked[static_cast<std::size_t>(j)]) out.push_back(j);
  return out;
}

Eigen::VectorXd actuator_lengths(const model::ResolvedActuation& act, const std::vector<Eigen::Isometry3d>& poses,
                                 const Eigen::VectorXd& q) {
  const Eigen::VectorXd L = model::tendon_lengths(act, poses, q);
  Eigen::VectorXd out = Eigen::VectorXd::Zero(act.actuators);
  for (std::size_t t = 0; t < act.routes.size(); ++t) out[act.routes[t].actuator] += act.routes[t].ratio * L[static_cast<Eigen::Index>(t)];
  return out;
}

// Rotation vector of a rotation (angle below pi).
Eigen::Vector3d log_rotation(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

}  // namespace

Eigen::VectorXd compliant_residual(const CompliantSystem& sys, const Eigen::VectorXd& qf, const Vector6d& u,
                                   const Vector6d& w) {
  const model::HandModel& m = *sys.model;
  const blocks::GraspBlocks& b = *sys.blocks;
  const pool::Grasp& g = *sys.grasp;
  const std::vector<int> fd = free_dofs(sys);
  Eigen::VectorXd q = g.q;
  for (std::size_t a = 0; a < fd.size(); ++a) q[fd[a]] = qf[static_cast<Eigen::Index>(a)];

  std::vector<Eigen::Isometry3d> poses;
  model::forward_kinematics(m, q, poses);
  const int n = m.dofs();
  const Eigen::Vector3d x = u.head<3>(), theta = u.tail<3>();
  const double angle = theta.norm();
  const Eigen::Matrix3d R =
      angle > 0 ? Eigen::AngleAxisd(angle, theta / angle).toRotationMatrix() : Eigen::Matrix3d::Identity();

  Eigen::VectorXd tau = Eigen::VectorXd::Zero(n);
  Vector6d wc = Vector6d::Zero();
  Eigen::MatrixXd Jv(3, n), Jw(3, n);
  for (std::size_t i = 0; i < b.contacts.size(); ++i) {
    const blocks::ContactFrame& f = b.contacts[i];
    const ContactStiffness& k = sys.contacts[i];
    const std::size_t link = static_cast<std::size_t>(f.link);
    const Eigen::Vector3d local = b.poses[link].inverse() * f.point;
    const Eigen::Vector3d ph = poses[link] * local;
    const Eigen::Vector3d r = f.point - b.object_origin;
    const Eigen::Vector3d po = b.object_origin + x + R * r;
    const Eigen::Vector3d& nn = f.normal;
    const Eigen::Matrix3d P = nn * nn.transpose();
    const Eigen::Vector3d lambda =
        sys.load.forces[i] + (k.normal * P + k.tangential * (Eigen::Matrix3d::Identity() - P)) * (ph - po);
    model::point_jacobian(m, poses, f.link, ph, Jv, Jw);
    tau.noalias() += Jv.transpose() * lambda;
    double torsion = 0.0;
    if (f.rows == 4) {
      const double turn_link = nn.dot(log_rotation(poses[link].linear() * b.poses[link].linear().transpose()));
      torsion = sys.load.torsions[i] + k.torsional * (turn_link - nn.dot(theta));
      tau.noalias() += Jw.transpose() * (nn * torsion);
    }
    wc.head<3>() += lambda;
    wc.tail<3>() += (R * r).cross(lambda) + torsion * nn;
  }
  // Tendon and springs: J_c' lambda = J_d' delta - K_q (q - rest).
  const model::ResolvedActuation& act = *sys.actuation;
  if (act.actuators > 0) {
    Eigen::MatrixXd Jd;
    if (model::tendon_jacobian(m, act, poses, Jd)) {
      Eigen::VectorXd delta = sys.load.tendon;
      if (sys.settings.tendon == TendonModel::locked) {
        std::vector<Eigen::Isometry3d> ref;
        model::forward_kinematics(m, g.q, ref);
        delta += sys.settings.tendon_stiffness * (actuator_lengths(act, poses, q) - actuator_lengths(act, ref, g.q));
      }
      tau -= Jd.transpose() * delta;
    }
  }
  tau += act.stiffness.cwiseProduct(q - act.rest);

  Eigen::VectorXd res(static_cast<Eigen::Index>(fd.size()) + 6);
  for (std::size_t a = 0; a < fd.size(); ++a) res[static_cast<Eigen::Index>(a)] = tau[fd[a]];
  res.tail<6>() = wc + w;
  return res;
}

CompliantSolution solve_compliant_equilibrium(const CompliantSystem& sys, const Vector6d& w, double tolerance,
                                              int max_iterations) {
  const std::vector<int> fd = free_dofs(sys);
  const Eigen::Index nf = static_cast<Eigen::Index>(fd.size());
  Eigen::VectorXd z = Eigen::VectorXd::Zero(nf + 6);
  for (Eigen::Index a = 0; a < nf; ++a) z[a] = sys.grasp->q[fd[static_cast<std::size_t>(a)]];
  auto residual = [&](const Eigen::VectorXd& v) {
    return compliant_residual(sys, v.head(nf), Vector6d(v.tail<6>()), w);
  };
  CompliantSolution out;
  Eigen::VectorXd r = residual(z);
  const double h = 1e-7;
  for (out.iterations = 0; out.iterations < max_iterations; ++out.iterations) {
    // Newton step with a central-difference Jacobian (its error, O(h^2), only
    // slows the convergence; the solution is where the residual vanishes).
    Eigen::MatrixXd Jr(nf + 6, nf + 6);
    for (Eigen::Index k = 0; k < nf + 6; ++k) {
      Eigen::VectorXd zp = z, zm = z;
      zp[k] += h;
      zm[k] -= h;
      Jr.col(k) = (residual(zp) - residual(zm)) / (2 * h);
    }
    const Eigen::VectorXd step = Jr.fullPivLu().solve(-r);
    z += step;
    r = residual(z);
    if (step.lpNorm<Eigen::Infinity>() < tolerance) {
      out.converged = true;
      ++out.iterations;
      break;
    }
  }
  out.residual = r.lpNorm<Eigen::Infinity>();
  out.q = sys.grasp->q;
  for (Eigen::Index a = 0; a < nf; ++a) out.q[fd[static_cast<std::size_t>(a)]] = z[a];
  out.u = z.tail<6>();
  return out;
}

}  // namespace eigenhand::stiffness
