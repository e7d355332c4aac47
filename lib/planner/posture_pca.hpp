// Eigengrasps by principal component analysis of recorded postures (thesis
// ch. 3: the eigengrasps of Santello et al. are the principal components of
// recorded hand postures). The covariance of the postures is decomposed by
// Eigen's SelfAdjointEigenSolver; the k leading eigenvectors become the
// eigengrasps, the mean posture the origin, and the range of the recorded
// amplitudes the amplitude limits.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "lib/model/hand_model.hpp"
#include "lib/planner/eigengrasps.hpp"

namespace eigenhand::planner {

struct PostureTable {
  std::string file;
  Eigen::MatrixXd postures;  // N x dofs, in the model's dof order
  std::vector<int> lines;    // file line of each row
};

// Reads a CSV of postures: a header naming one column per joint of the
// design (any order, each dof exactly once), then one row of angles per
// posture. Blank lines and lines starting with '#' are skipped. A row outside
// the joint limits, a field that is not a finite number, or a header that
// does not name the design's joints is an io::InputError(file, line, why).
PostureTable read_postures_csv(const std::string& path, const model::HandModel& model);

struct PcaFit {
  EigengraspFile eigengrasps;   // the k leading components (variance = their fractions)
  Eigen::VectorXd eigenvalues;  // all, descending (variance along each component, rad^2)
  Eigen::MatrixXd components;   // dofs x dofs, columns in the same order, unit
  double total_variance = 0.0;  // trace of the covariance
  int samples = 0;
};

// PCA of the rows of `postures` (N x dofs, N >= 2). Each component's sign
// makes its largest-magnitude entry positive (deterministic output).
// Throws std::invalid_argument if k is not in [1, dofs] or the data have
// (numerically) no variance along the k-th component.
PcaFit fit_eigengrasps(const Eigen::MatrixXd& postures, int k, const model::HandModel& model);

// Principal angles (radians, ascending) between the column spans of a and b
// (both dofs x k, any bases).
Eigen::VectorXd principal_angles(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b);

}  // namespace eigenhand::planner
