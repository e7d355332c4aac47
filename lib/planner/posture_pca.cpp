#include "lib/planner/posture_pca.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <Eigen/SVD>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "lib/io/csv_fields.hpp"
#include "lib/io/input_error.hpp"
#include "lib/pool/pool_writer.hpp"

namespace eigenhand::planner {
using io::InputError;

namespace {

using io::csv_number;
using io::csv_split;
using io::csv_trim;

}  // namespace

PostureTable read_postures_csv(const std::string& path, const model::HandModel& m) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "cannot open file");
  PostureTable t;
  t.file = path;
  Eigen::VectorXd lower, upper;
  joint_limits(m, lower, upper);
  std::vector<int> column_dof;  // column -> dof
  std::vector<std::vector<double>> rows;
  std::string line;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    // A UTF-8 byte order mark (spreadsheets write one) is not part of the first column's name.
    if (lineno == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);
    const std::string s = csv_trim(line);
    if (s.empty() || s[0] == '#') continue;
    const std::vector<std::string> fields = csv_split(s);
    if (column_dof.empty()) {  // the header
      std::vector<int> seen(static_cast<std::size_t>(m.dofs()), 0);
      for (const std::string& name : fields) {
        const int j = m.joint_index(name);
        if (j < 0) throw InputError(path, lineno, "column '" + name + "' is not a joint of design '" + m.name + "'");
        const int dof = m.joints[static_cast<std::size_t>(j)].dof;
        if (dof < 0 && m.joints[static_cast<std::size_t>(j)].mimic >= 0)
          throw InputError(path, lineno, "column '" + name + "' is a mimic joint: list its master only");
        if (dof < 0) throw InputError(path, lineno, "column '" + name + "' is a fixed joint");
        if (seen[static_cast<std::size_t>(dof)]++) throw InputError(path, lineno, "column '" + name + "' appears twice");
        column_dof.push_back(dof);
      }
      for (int i = 0; i < m.dofs(); ++i)
        if (!seen[static_cast<std::size_t>(i)])
          throw InputError(path, lineno,
                           "no column for joint '" +
                               m.joints[static_cast<std::size_t>(m.dof_joints[static_cast<std::size_t>(i)])].name +
                               "' (one column per joint of the design)");
      continue;
    }
    if (fields.size() != column_dof.size())
      throw InputError(path, lineno,
                       std::to_string(fields.size()) + " fields, the header has " + std::to_string(column_dof.size()));
    std::vector<double> row(static_cast<std::size_t>(m.dofs()));
    for (std::size_t c = 0; c < fields.size(); ++c) {
      double v = 0;
      if (!csv_number(fields[c], &v))
        throw InputError(path, lineno, "field " + std::to_string(c + 1) + " is not a finite number: '" + fields[c] + "'");
      const int dof = column_dof[c];
      if (v < lower[dof] || v > upper[dof])
        throw InputError(path, lineno,
                         "joint '" + m.joints[static_cast<std::size_t>(m.dof_joints[static_cast<std::size_t>(dof)])].name +
                             "' = " + fields[c] + " lies outside its limits [" + pool::format_number(lower[dof]) + ", " +
                             pool::format_number(upper[dof]) + "]");
      row[static_cast<std::size_t>(dof)] = v;
    }
    rows.push_back(std::move(row));
    t.lines.push_back(lineno);
  }
  if (column_dof.empty()) throw InputError(path, 0, "empty file: expected a header naming the joints");
  if (rows.size() < 2) throw InputError(path, lineno, "needs at least 2 postures, found " + std::to_string(rows.size()));
  if (std::all_of(rows.begin(), rows.end(), [&](const std::vector<double>& r) { return r == rows.front(); }))
    throw InputError(path, t.lines.front(),
                     "postures: all " + std::to_string(rows.size()) + " postures (lines " + std::to_string(t.lines.front()) +
                         "-" + std::to_string(t.lines.back()) +
                         ") are the same: no variance to fit eigengrasps to (record postures that differ)");
  t.postures.resize(static_cast<Eigen::Index>(rows.size()), m.dofs());
  for (std::size_t r = 0; r < rows.size(); ++r)
    for (int c = 0; c < m.dofs(); ++c) t.postures(static_cast<Eigen::Index>(r), c) = rows[r][static_cast<std::size_t>(c)];
  return t;
}

PcaFit fit_eigengrasps(const Eigen::MatrixXd& x, int k, const model::HandModel& m) {
  const int d = m.dofs();
  if (x.cols() != d) throw std::invalid_argument("postures have " + std::to_string(x.cols()) + " columns, the design " + std::to_string(d) + " dofs");
  if (x.rows() < 2) throw std::invalid_argument("PCA needs at least 2 postures");
  if (k < 1 || k > d) throw std::invalid_argument("-k must lie in [1, " + std::to_string(d) + "]");
  // Identical postures: their rounded mean can differ from them by an ulp,
  // and that noise would pass for variance.
  if ((x.rowwise() - x.row(0)).cwiseAbs().maxCoeff() == 0)
    throw std::invalid_argument("the postures are all the same: no variance to explain");
  const Eigen::RowVectorXd mean = x.colwise().mean();
  const Eigen::MatrixXd centred = x.rowwise() - mean;
  const Eigen::MatrixXd cov = centred.transpose() * centred / static_cast<double>(x.rows() - 1);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(cov);
  if (es.info() != Eigen::Success) throw std::runtime_error("SelfAdjointEigenSolver did not converge");
  PcaFit f;
  f.samples = static_cast<int>(x.rows());
  f.eigenvalues.resize(d);
  f.components.resize(d, d);
  for (int i = 0; i < d; ++i) {  // ascending -> descending
    f.eigenvalues[i] = std::max(0.0, es.eigenvalues()[d - 1 - i]);
    Eigen::VectorXd v = es.eigenvectors().col(d - 1 - i);
    Eigen::Index at = 0;
    v.cwiseAbs().maxCoeff(&at);
    if (v[at] < 0) v = -v;
    f.components.col(i) = v;
  }
  f.total_variance = f.eigenvalues.sum();
  if (!(f.total_variance > 0)) throw std::invalid_argument("the postures are all the same: no variance to explain");
  if (!(f.eigenvalues[k - 1] > 1e-12 * f.eigenvalues[0]))
    throw std::invalid_argument("the postures have no variance along component " + std::to_string(k) +
                                " (they span fewer than " + std::to_string(k) + " dimensions): use a smaller -k");

  Eigen::VectorXd lower, upper;
  joint_limits(m, lower, upper);
  // The origin: the mean posture, inside the joint limits as every posture
  // is (the rounded mean of values all at a limit can lie an ulp beyond it,
  // e.g. (1.6 + 1.6 + 1.6) / 3, and load_eigengrasps refuses such an origin).
  const Eigen::VectorXd origin = mean.transpose().cwiseMax(lower).cwiseMin(upper);
  const Eigen::MatrixXd basis = f.components.leftCols(k);
  const Eigen::MatrixXd amplitudes = (x.rowwise() - origin.transpose()) * basis;  // N x k (orthonormal basis)
  Eigen::VectorXd amin = amplitudes.colwise().minCoeff().transpose(), amax = amplitudes.colwise().maxCoeff().transpose();
  for (int i = 0; i < k; ++i)  // a component of rounding noise only (load_eigengrasps wants min < max)
    if (!(amin[i] < amax[i]))
      throw std::invalid_argument("the postures have no spread along component " + std::to_string(i + 1) +
                                  " (all their amplitudes are equal): use a smaller -k");
  std::vector<std::string> names;
  for (int i = 0; i < k; ++i) names.push_back("pc" + std::to_string(i + 1));
  f.eigengrasps.design = m.name;
  f.eigengrasps.space = EigengraspSpace(origin, basis, amin, amax, lower, upper, names);
  for (int i = 0; i < k; ++i) f.eigengrasps.variance.push_back(f.eigenvalues[i] / f.total_variance);
  return f;
}

Eigen::VectorXd principal_angles(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  if (a.rows() != b.rows() || a.cols() != b.cols() || a.cols() > a.rows())
    throw std::invalid_argument("principal_angles: needs two bases of the same shape, dofs x k with k <= dofs");
  const Eigen::MatrixXd qa = Eigen::HouseholderQR<Eigen::MatrixXd>(a).householderQ() * Eigen::MatrixXd::Identity(a.rows(), a.cols());
  const Eigen::MatrixXd qb = Eigen::HouseholderQR<Eigen::MatrixXd>(b).householderQ() * Eigen::MatrixXd::Identity(b.rows(), b.cols());
  // Sines of the angles: singular values of the part of qb outside span(qa)
  // (accurate for small angles, where acos of the cosines is not).
  const Eigen::MatrixXd rest = qb - qa * (qa.transpose() * qb);
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(rest);
  const Eigen::VectorXd s = svd.singularValues();  // k of them, descending
  Eigen::VectorXd angles(s.size());
  for (Eigen::Index i = 0; i < s.size(); ++i) angles[i] = std::asin(std::clamp(s[s.size() - 1 - i], 0.0, 1.0));
  return angles;
}

}  // namespace eigenhand::planner
