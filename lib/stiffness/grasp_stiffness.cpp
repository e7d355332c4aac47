#include "lib/stiffness/grasp_stiffness.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <Eigen/SVD>
#include <algorithm>

#include "lib/analysis/equilibrium.hpp"
#include "lib/contact/wrench_samples.hpp"
#include "lib/model/kinematics.hpp"
#include "lib/model/tendon.hpp"

namespace eigenhand::stiffness {

const char* to_string(TendonModel t) { return t == TendonModel::locked ? "locked" : "constant_force"; }

GraspLoad load_from_equilibrium(const pool::Grasp& g, const blocks::GraspBlocks& b, int friction_edges,
                                const analysis::EquilibriumResult& r) {
  GraspLoad load;
  const std::size_t nc = b.contacts.size();
  load.forces.assign(nc, Eigen::Vector3d::Zero());
  load.torsions.assign(nc, 0.0);
  for (std::size_t i = 0; i < nc; ++i) {
    const blocks::ContactFrame& f = b.contacts[i];
    const pool::Contact& c = g.contacts[i];
    const Eigen::MatrixXd gen = contact::unit_normal_generators(c.model, f.normal, c.friction, c.torsion, friction_edges);
    const Eigen::VectorXd w = gen * r.y.segment(f.col0, f.cols);
    load.forces[i] = w.head<3>();
    if (w.size() == 4) load.torsions[i] = w[3];
  }
  load.tendon = r.tendon_forces;
  for (const auto& [dof, side] : g.stops) load.locked_dofs.push_back(dof);
  return load;
}

namespace {

Eigen::Matrix3d cross_matrix(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

// Joint torques the fixed contact loads give at posture q: sum over contacts
// of Jv' lambda0 + Jw' n0 m0, the points fixed to their links, the force and
// torsion axes fixed in the base frame. Its q-derivative is H_J.
Eigen::VectorXd contact_torques(const model::HandModel& m, const Eigen::VectorXd& q,
                                const std::vector<Eigen::Vector3d>& local_points, const blocks::GraspBlocks& b,
                                const GraspLoad& load) {
  std::vector<Eigen::Isometry3d> poses;
  model::forward_kinematics(m, q, poses);
  const int n = m.dofs();
  Eigen::MatrixXd Jv(3, n), Jw(3, n);
  Eigen::VectorXd tau = Eigen::VectorXd::Zero(n);
  for (std::size_t i = 0; i < b.contacts.size(); ++i) {
    const blocks::ContactFrame& f = b.contacts[i];
    const Eigen::Vector3d p = poses[static_cast<std::size_t>(f.link)] * local_points[i];
    model::point_jacobian(m, poses, f.link, p, Jv, Jw);
    tau.noalias() += Jv.transpose() * load.forces[i];
    if (f.rows == 4) tau.noalias() += Jw.transpose() * (f.normal * load.torsions[i]);
  }
  return tau;
}

// Tendon torques at constant tensions: J_d(q)' delta0. Its q-derivative is T_q.
Eigen::VectorXd tendon_torques(const model::HandModel& m, const model::ResolvedActuation& act, const Eigen::VectorXd& q,
                               const Eigen::VectorXd& delta) {
  std::vector<Eigen::Isometry3d> poses;
  model::forward_kinematics(m, q, poses);
  Eigen::MatrixXd Jd;
  model::tendon_jacobian(m, act, poses, Jd);
  if (Jd.rows() == 0) return Eigen::VectorXd::Zero(m.dofs());
  return Jd.transpose() * delta;
}

// Central differences (step h, error O(h^2)) of a map R^n -> R^n.
template <class F>
Eigen::MatrixXd central_jacobian(const Eigen::VectorXd& q, double h, F&& f) {
  const Eigen::Index n = q.size();
  Eigen::MatrixXd out(n, n);
  for (Eigen::Index k = 0; k < n; ++k) {
    Eigen::VectorXd qp = q, qm = q;
    qp[k] += h;
    qm[k] -= h;
    out.col(k) = (f(qp) - f(qm)) / (2.0 * h);
  }
  return out;
}

// Orthonormal basis of the range of M (columns with singular value above tol).
Eigen::MatrixXd range_basis(const Eigen::MatrixXd& M, double tol) {
  if (M.cols() == 0 || M.rows() == 0) return Eigen::MatrixXd(M.rows(), 0);
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(M, Eigen::ComputeThinU);
  int r = 0;
  for (Eigen::Index i = 0; i < svd.singularValues().size(); ++i)
    if (svd.singularValues()[i] > tol) ++r;
  return svd.matrixU().leftCols(r);
}

// Orthonormal basis of the null space of M (n columns), singular values <= tol.
Eigen::MatrixXd null_basis(const Eigen::MatrixXd& M, double tol) {
  const Eigen::Index n = M.cols();
  if (n == 0) return Eigen::MatrixXd(0, 0);
  if (M.rows() == 0) return Eigen::MatrixXd::Identity(n, n);
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(M, Eigen::ComputeFullV);
  int r = 0;
  for (Eigen::Index i = 0; i < svd.singularValues().size(); ++i)
    if (svd.singularValues()[i] > tol) ++r;
  return svd.matrixV().rightCols(n - r);
}

Ellipsoid ellipsoid(const Eigen::MatrixXd& M) {
  Ellipsoid e;
  if (M.cols() == 0) {
    e.axes.resize(M.rows(), 0);
    e.lengths.resize(0);
    return e;
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(M, Eigen::ComputeThinU);
  e.axes = svd.matrixU();
  e.lengths = svd.singularValues();
  // A deterministic sign: the largest component of each axis positive.
  for (Eigen::Index j = 0; j < e.axes.cols(); ++j) {
    Eigen::Index k = 0;
    e.axes.col(j).cwiseAbs().maxCoeff(&k);
    if (e.axes(k, j) < 0) e.axes.col(j) *= -1.0;
  }
  return e;
}

}  // namespace

namespace {

// Contact-row stiffness K_c, grasp map G (contact-row force -> object wrench
// about the origin) and the geometric term of G's variation H_G; the contact
// points in their links' frames (for the variation of J).
std::vector<Eigen::Vector3d> contact_rows(const blocks::GraspBlocks& b, const GraspLoad& load,
                                          const std::vector<ContactStiffness>& contacts, const StiffnessSettings& s,
                                          GraspStiffness& out) {
  const Eigen::Index rows = b.Jc.rows();
  out.Kc = Eigen::MatrixXd::Zero(rows, rows);
  out.Gc = Eigen::MatrixXd::Zero(6, rows);
  out.HG.setZero();
  std::vector<Eigen::Vector3d> local_points(b.contacts.size());
  for (std::size_t i = 0; i < b.contacts.size(); ++i) {
    const blocks::ContactFrame& f = b.contacts[i];
    const ContactStiffness& k = contacts[i];
    const Eigen::Vector3d& nn = f.normal;
    const Eigen::Vector3d r = f.point - b.object_origin;
    const Eigen::Matrix3d P = nn * nn.transpose();
    out.Kc.block(f.row0, f.row0, 3, 3) = k.normal * P + k.tangential * (Eigen::Matrix3d::Identity() - P);
    out.Gc.block(0, f.row0, 3, 3) = Eigen::Matrix3d::Identity();
    out.Gc.block(3, f.row0, 3, 3) = cross_matrix(r);
    if (f.rows == 4) {
      out.Kc(f.row0 + 3, f.row0 + 3) = k.torsional;
      out.Gc.block(3, f.row0 + 3, 3, 1) = nn;
    }
    // d/dtheta of (R r) x lambda0 at R = I: (theta x r) x lambda0 = [lambda0]x [r]x theta.
    if (s.geometric_terms) out.HG.block<3, 3>(3, 3) += cross_matrix(load.forces[i]) * cross_matrix(r);
    local_points[i] = b.poses[static_cast<std::size_t>(f.link)].inverse() * f.point;
  }
  return local_points;
}

// The hand's terms (dofs x dofs): H_J (J's variation under the contact
// forces) and T_q (the tendon torque's variation), into out; returns the
// actuation input -> joint torque map P = J_d' E, E = I (tension change, N)
// or K_d (motor displacement, m, locked tendon).
Eigen::MatrixXd hand_terms(const model::HandModel& m, const model::ResolvedActuation& act, const pool::Grasp& g,
                           const blocks::GraspBlocks& b, const GraspLoad& load,
                           const std::vector<Eigen::Vector3d>& local_points, const StiffnessSettings& s,
                           GraspStiffness& out) {
  const int n = b.dofs, na = b.actuators;
  const double h = 1e-6;
  out.HJ = Eigen::MatrixXd::Zero(n, n);
  out.Tq = Eigen::MatrixXd::Zero(n, n);
  if (s.geometric_terms) {
    out.HJ = central_jacobian(g.q, h, [&](const Eigen::VectorXd& q) { return contact_torques(m, q, local_points, b, load); });
    if (na > 0 && b.tendons_defined)
      out.Tq = central_jacobian(g.q, h, [&](const Eigen::VectorXd& q) { return tendon_torques(m, act, q, load.tendon); });
  }
  Eigen::MatrixXd P = Eigen::MatrixXd::Zero(n, na);
  if (na > 0 && b.tendons_defined) {
    const Eigen::MatrixXd JdT = b.Jd.transpose();
    if (s.tendon == TendonModel::locked) {
      out.Tq -= s.tendon_stiffness * JdT * b.Jd;
      P = s.tendon_stiffness * JdT;
    } else {
      P = JdT;
    }
  }
  return P;
}

// The hand condensed onto the object: the dofs that move (stops hold the
// others), A and B over them, and K = G K_c G' - H_G - B' A^-1 B. A may be
// singular (a joint no spring, tendon or contact holds): the minimum-norm
// solve then leaves its free motion out, which loads nothing.
struct Condensed {
  Eigen::MatrixXd Jf, AinvB, AinvP;
};

Condensed condense(const model::ResolvedActuation& act, const GraspLoad& load, const Eigen::MatrixXd& P,
                   const StiffnessSettings& s, GraspStiffness& out) {
  const int n = static_cast<int>(out.J.cols());
  const Eigen::Index rows = out.J.rows(), na = P.cols();
  Eigen::MatrixXd Kq = Eigen::MatrixXd::Zero(n, n);
  for (int j = 0; j < n; ++j) Kq(j, j) = act.stiffness[j];
  std::vector<bool> locked(static_cast<std::size_t>(n), false);
  for (int d : load.locked_dofs) locked[static_cast<std::size_t>(d)] = true;
  for (int j = 0; j < n; ++j)
    if (!locked[static_cast<std::size_t>(j)]) out.free_dofs.push_back(j);
  const Eigen::Index nf = static_cast<Eigen::Index>(out.free_dofs.size());
  Condensed c;
  c.Jf.resize(rows, nf);
  Eigen::MatrixXd Pf(nf, na), Hf(nf, nf);
  for (Eigen::Index a = 0; a < nf; ++a) {
    const int da = out.free_dofs[static_cast<std::size_t>(a)];
    c.Jf.col(a) = out.J.col(da);
    Pf.row(a) = P.row(da);
    for (Eigen::Index k = 0; k < nf; ++k) {
      const int dk = out.free_dofs[static_cast<std::size_t>(k)];
      Hf(a, k) = out.HJ(da, dk) - out.Tq(da, dk) + Kq(da, dk);
    }
  }
  out.A = c.Jf.transpose() * out.Kc * c.Jf + Hf;
  out.B = c.Jf.transpose() * out.Kc * out.Gc.transpose();
  c.AinvB = Eigen::MatrixXd::Zero(nf, 6);
  c.AinvP = Eigen::MatrixXd::Zero(nf, na);
  if (nf > 0) {
    Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> Ainv;
    Ainv.setThreshold(s.rank_tolerance);
    Ainv.compute(out.A);
    out.hand_rank = static_cast<int>(Ainv.rank());
    c.AinvB = Ainv.solve(out.B);
    c.AinvP = Ainv.solve(Pf);
  }
  const Matrix6d Koo = out.Gc * out.Kc * out.Gc.transpose() - out.HG;
  out.K = Koo - out.B.transpose() * c.AinvB;
  return c;
}

// The scaled metric K_s = S K S (wrench (f, tau/rho) per twist (v, rho w)):
// its asymmetry, eigen-decomposition (signs fixed) and the compliance C
// (pseudo-inverse, with the rank). Returns S.
Matrix6d scaled_spectrum(const StiffnessSettings& s, GraspStiffness& out) {
  Vector6d sd;
  sd << 1, 1, 1, 1 / s.rho, 1 / s.rho, 1 / s.rho;
  const Matrix6d S = sd.asDiagonal();
  const Matrix6d Ks = S * out.K * S;
  const double knorm = Ks.norm();
  out.asymmetry = knorm > 0 ? (Ks - Ks.transpose()).norm() / knorm : 0.0;
  // The decompositions on dynamic-size matrices: at 6 x 6 they run in
  // microseconds either way, and the fixed-size ones were a third of this
  // file's compile time (43 -> 31 CPU s, clang 14 -O3).
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(Eigen::MatrixXd(0.5 * (Ks + Ks.transpose())));
  out.eigenvalues = eig.eigenvalues();
  out.eigenvectors = eig.eigenvectors();
  for (int j = 0; j < 6; ++j) {
    Eigen::Index k = 0;
    out.eigenvectors.col(j).cwiseAbs().maxCoeff(&k);
    if (out.eigenvectors(k, j) < 0) out.eigenvectors.col(j) *= -1.0;
  }
  Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> Kinv;
  Kinv.setThreshold(s.rank_tolerance);
  Kinv.compute(Eigen::MatrixXd(Ks));
  out.rank = static_cast<int>(Kinv.rank());
  out.C = S * Matrix6d(Kinv.pseudoInverse()) * S;
  return S;
}

// Responses: du = C (dw + F da), dq = A^-1 (B du + P da), dlambda = K_c (J dq
// - G' du); the internal forces: null(G) in contact rows (all), and those the
// actuation reaches with the object still (inputs in the null space of F);
// the rigid motions and the ellipsoids.
void responses(const Condensed& c, const Matrix6d& S, const StiffnessSettings& s, GraspStiffness& out) {
  const Eigen::Index rows = out.J.rows(), na = c.AinvP.cols();
  const Eigen::MatrixXd F = out.B.transpose() * c.AinvP;  // 6 x na, wrench on the held object
  out.wrench_per_input = F;
  out.motion_per_input = out.C * F;
  out.force_per_input = out.Kc * (c.Jf * (c.AinvB * out.motion_per_input + c.AinvP) - out.Gc.transpose() * out.motion_per_input);
  out.force_per_wrench = out.Kc * (c.Jf * c.AinvB * out.C - out.Gc.transpose() * out.C);
  const double gscale = std::max(1.0, (S * out.Gc).norm());
  out.internal_dimension = static_cast<int>(null_basis(S * out.Gc, 1e-9 * gscale).cols());
  const Eigen::MatrixXd SF = S * F;
  const double fscale = std::max(out.force_per_input.norm(), SF.norm());
  const double ctol = 1e-6 * fscale;
  if (na > 0 && fscale > 0) {
    const Eigen::MatrixXd Na = null_basis(SF, ctol);
    out.internal_forces = range_basis(out.force_per_input * Na, ctol);
    const Eigen::MatrixXd Nl = null_basis(out.force_per_input, ctol);
    Eigen::MatrixXd St = Eigen::MatrixXd::Identity(6, 6);
    St.bottomRightCorner(3, 3) *= s.rho;
    const Eigen::MatrixXd Vs = St * out.motion_per_input;
    out.rigid_motions = range_basis(Vs * Nl, 1e-9 * std::max(Vs.norm(), 1e-300));
    out.kinematic = ellipsoid(Vs);
  } else {
    out.internal_forces.resize(rows, 0);
    out.rigid_motions.resize(6, 0);
    out.kinematic = ellipsoid(Eigen::MatrixXd(6, 0));
  }
  out.force = ellipsoid(SF);
}

}  // namespace

GraspStiffness grasp_stiffness(const model::HandModel& m, const model::ResolvedActuation& act, const pool::Grasp& g,
                               const blocks::GraspBlocks& b, const GraspLoad& load,
                               const std::vector<ContactStiffness>& contacts, const StiffnessSettings& s) {
  GraspStiffness out;
  out.contacts = contacts;
  const std::vector<Eigen::Vector3d> local_points = contact_rows(b, load, contacts, s, out);
  out.J = b.Jc;
  const Eigen::MatrixXd P = hand_terms(m, act, g, b, load, local_points, s, out);
  const Condensed c = condense(act, load, P, s, out);
  const Matrix6d S = scaled_spectrum(s, out);
  responses(c, S, s, out);
  return out;
}

}  // namespace eigenhand::stiffness
