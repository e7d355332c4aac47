// A hand-built design QP of the planar two-finger gripper (tests only): the
// blocks written from the planar kinematics, independently of lib/design.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <utility>
#include <vector>

#include "solvers/block_qp.hpp"

namespace eigenhand::test {

using Eigen::MatrixXd;
using Eigen::VectorXd;

// Design-shaped blocks without lib/design: the global design QP of a planar two-finger gripper
// (conventions "Global design QP" and "Design parameters of the shipped two-finger gripper",
// built as lib/design/design_problem.cpp does). Fingers in the base x-y plane, 3 joints each about
// -z (left) / +z (right), consecutive joint centres 0.04 m apart, bases at x = -+0.03; contacts in
// edge form (k = 8 friction edges; soft: 3k + 2 samples with torsion 0.002 m); per grasp
// Aeq = [G force rows; G torque rows / 0.05; ones], beq = (0, .., 0, F), M = J_c' D, and the
// closed-form tendon/spring torques tau_i = l_i cos(q_i/2) + r sin(q_i/2) - k_i q_i, all scaled
// as the design problem is (torques by delta * length_scale, l by 5 mm, k by 0.002 N m/rad).
// These blocks are rank-deficient in the planar ways: joint torques are combinations of the
// in-plane wrench rows, joints beyond the last contact give zero rows of M, edges mirrored out of
// the plane give identical columns of M, and the optima are degenerate.
struct PlanarContact {
  int finger;  // 0 left, 1 right, -1 palm
  int link;    // 0..2 (proximal .. distal) on a finger
  double px, py, nx, ny;  // in the link's frame (palm: base frame)
  double mu;
  bool soft;
};
struct PlanarGrasp {
  double q[6];  // left_1..3, right_1..3
  double ox, oy;  // object origin
  std::vector<PlanarContact> contacts;
};

inline solvers::BlockQp planar_design_qp(const std::vector<PlanarGrasp>& grasps, double F = 0.1, int k = 8) {
  using Eigen::Index;
  using Eigen::Vector3d;
  const double r = 0.004, link = 0.04, w = 0.06, rho = 0.05, torsion = 0.002, kPi = 3.14159265358979323846;
  const double torque_scale = 1.0 * rho, l_scale = 0.005, k_scale = 0.002;
  solvers::BlockQp qp;
  qp.p_lower = VectorXd(12), qp.p_upper = VectorXd(12);
  qp.p_lower << VectorXd::Constant(6, -0.005 / l_scale), VectorXd::Constant(6, 0.001 / k_scale);
  qp.p_upper << VectorXd::Constant(6, 0.005 / l_scale), VectorXd::Constant(6, 0.002 / k_scale);
  qp.C.resize(0, 12), qp.d.resize(0);
  for (const PlanarGrasp& g : grasps) {
    // Joint centres and link frames: left links rotate about -z (x -> (cos, -sin)), right about +z.
    Vector3d centre[2][3], ex[2][3], ey[2][3];
    for (int f = 0; f < 2; ++f) {
      const double s = f == 0 ? -1.0 : 1.0;
      Vector3d c(f == 0 ? -w / 2 : w / 2, 0, 0);
      double phi = 0;
      for (int i = 0; i < 3; ++i) {
        phi += g.q[3 * f + i];
        centre[f][i] = c;
        ex[f][i] = Vector3d(std::cos(phi), s * std::sin(phi), 0);
        ey[f][i] = Vector3d(-s * std::sin(phi), std::cos(phi), 0);
        c += link * ey[f][i];
      }
    }
    std::vector<Eigen::VectorXd> Gcols, Mcols;
    for (const PlanarContact& c : g.contacts) {
      Vector3d p(c.px, c.py, 0), n(c.nx, c.ny, 0);
      if (c.finger >= 0) {
        p = centre[c.finger][c.link] + c.px * ex[c.finger][c.link] + c.py * ey[c.finger][c.link];
        n = c.nx * ex[c.finger][c.link] + c.ny * ey[c.finger][c.link];
      }
      const Vector3d t1 = n.cross(Vector3d::UnitZ()).normalized(), t2 = n.cross(t1);
      // Edge-form generators: [n; 0] and [n + force of sample; torsion of sample along n].
      std::vector<std::pair<Vector3d, double>> gen = {{n, 0.0}};
      auto edge = [&](int j, double scale) { return Vector3d(c.mu * scale * (std::cos(2 * kPi * j / k) * t1 + std::sin(2 * kPi * j / k) * t2)); };
      for (int j = 0; j < k; ++j) gen.push_back({n + edge(j, 1.0), 0.0});
      if (c.soft) {
        gen.push_back({n, torsion}), gen.push_back({n, -torsion});
        for (int j = 0; j < k; ++j)
          for (double sg : {1.0, -1.0}) gen.push_back({n + edge(j, std::sqrt(0.5)), sg * torsion * std::sqrt(0.5)});
      }
      for (const auto& [f, tn] : gen) {
        Eigen::VectorXd gc(6), mc = Eigen::VectorXd::Zero(6);
        gc.head(3) = f;
        gc.tail(3) = (p - Vector3d(g.ox, g.oy, 0)).cross(f) + tn * n;
        for (int i = 0; c.finger >= 0 && i <= c.link; ++i) {
          const double axis = c.finger == 0 ? -1.0 : 1.0;  // joint axis along z
          mc[3 * c.finger + i] = axis * (p - centre[c.finger][i]).cross(f).z() / torque_scale;
        }
        Gcols.push_back(gc), Mcols.push_back(mc);
      }
    }
    const Index n = static_cast<Index>(Gcols.size());
    solvers::QpBlock b;
    b.Aeq.resize(7, n), b.M.resize(6, n);
    for (Index j = 0; j < n; ++j) {
      b.Aeq.col(j) << Gcols[j].head(3), Gcols[j].tail(3) / rho, 1.0;
      b.M.col(j) = Mcols[j];
    }
    b.beq = VectorXd::Zero(7), b.beq[6] = F;
    b.B = MatrixXd::Zero(6, 12), b.a.resize(6);
    for (int i = 0; i < 6; ++i) {
      b.B(i, i) = std::cos(g.q[i] / 2) * l_scale / torque_scale;
      b.B(i, 6 + i) = -g.q[i] * k_scale / torque_scale;
      b.a[i] = r * std::sin(g.q[i] / 2) / torque_scale;
    }
    qp.blocks.push_back(b);
  }
  return qp;
}

}  // namespace eigenhand::test
