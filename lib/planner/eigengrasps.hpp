// Eigengrasp subspaces (thesis ch. 3, (4.2)-(4.4)): a hand posture
//     q = q_m + sum_i a_i e_i,    a_i in [a_min_i, a_max_i],
// with q_m the origin ("mean") posture and e_i the eigengrasps, vectors over
// the design's dofs. A subspace lives in its own file beside the design,
// designs/<hand>/eigengrasps.yaml (format eigenhand-eigengrasps/1, README
// "Eigengrasp file"), which may also list the hand's "desired contact"
// locations (thesis Figure 4.1) for the planner's energies. Every error is an
// io::InputError naming the file and line.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "lib/model/hand_model.hpp"

namespace eigenhand::planner {

// A virtual contact location fixed to a link (thesis Figure 4.1): a point and
// the unit normal of the link's surface there, pointing away from the link
// (toward where the object should be), both in the link frame.
struct DesiredContact {
  int link = -1;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitX();
  int line = 0;  // where it stands in the file (0 if built in memory)
};

class EigengraspSpace {
 public:
  EigengraspSpace() = default;
  // origin: dofs; basis: dofs x k, linearly independent columns; limits: k
  // each; lower/upper: the joint limits (dofs). Throws std::invalid_argument
  // on wrong sizes, a rank-deficient basis or min > max.
  EigengraspSpace(Eigen::VectorXd origin, Eigen::MatrixXd basis, Eigen::VectorXd amplitude_min,
                  Eigen::VectorXd amplitude_max, Eigen::VectorXd joint_lower, Eigen::VectorXd joint_upper,
                  std::vector<std::string> names = {});

  int dofs() const { return static_cast<int>(origin_.size()); }
  int size() const { return static_cast<int>(basis_.cols()); }  // k, the number of eigengrasps
  const Eigen::VectorXd& origin() const { return origin_; }
  const Eigen::MatrixXd& basis() const { return basis_; }  // column i = e_i
  const Eigen::VectorXd& amplitude_min() const { return amin_; }
  const Eigen::VectorXd& amplitude_max() const { return amax_; }
  const Eigen::VectorXd& joint_lower() const { return lower_; }
  const Eigen::VectorXd& joint_upper() const { return upper_; }
  const std::vector<std::string>& names() const { return names_; }

  // q_m + E a, not clamped (whether it respects the joint limits is the caller's question).
  Eigen::VectorXd posture_unclamped(const Eigen::VectorXd& a) const;
  // q_m + E a, each joint clamped to its limits.
  Eigen::VectorXd posture(const Eigen::VectorXd& a) const;
  bool within_joint_limits(const Eigen::VectorXd& q, double tolerance = 0.0) const;
  // The least-squares amplitudes of q: argmin_a ||q - q_m - E a|| (exact for
  // q in the subspace; the part of q - q_m orthogonal to span(E) is dropped).
  // Not clamped to the amplitude limits.
  Eigen::VectorXd amplitudes(const Eigen::VectorXd& q) const;
  Eigen::VectorXd clamp_amplitudes(const Eigen::VectorXd& a) const;
  // posture(amplitudes(q)): q's orthogonal projection onto the subspace,
  // clamped to the joint limits (amplitudes not clamped).
  Eigen::VectorXd project(const Eigen::VectorXd& q) const;

 private:
  Eigen::VectorXd origin_;
  Eigen::MatrixXd basis_;
  Eigen::MatrixXd q_;  // dofs x k, orthonormal basis of span(E) (thin QR)
  Eigen::MatrixXd r_;  // k x k upper triangular, E = Q R
  Eigen::VectorXd amin_, amax_, lower_, upper_;
  std::vector<std::string> names_;
};

struct EigengraspFile {
  std::string file;
  std::string design;  // the design name the joint names refer to
  EigengraspSpace space;
  std::vector<double> variance;  // per eigengrasp, fraction explained (as fitted; empty if not given)
  std::vector<DesiredContact> desired_contacts;
};

// Reads and checks an eigengrasp file against `model` (its name must match
// the file's `design`). `path` is the file, or a folder holding eigengrasps.yaml.
EigengraspFile load_eigengrasps(const std::string& path, const model::HandModel& model);

// The file load_eigengrasps(path) reads.
std::string resolve_eigengrasp_file(const std::string& path);

// The joint limits of the model's dofs (a continuous joint: +-1e300).
void joint_limits(const model::HandModel& model, Eigen::VectorXd& lower, Eigen::VectorXd& upper);

// Renders a subspace as eigenhand-eigengrasps/1 (joints by name in dof order,
// numbers in shortest round-trip form, zero components left out), with
// `header` as comment lines on top; load_eigengrasps reads it back to the same
// doubles.
std::string render_eigengrasps(const EigengraspFile& f, const model::HandModel& model, const std::string& header = "");

}  // namespace eigenhand::planner
