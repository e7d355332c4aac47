#include "lib/planner/eigengrasps.hpp"

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "lib/io/strict_yaml.hpp"
#include "lib/pool/pool_writer.hpp"

namespace eigenhand::planner {
namespace fs = std::filesystem;
using io::InputError;
using io::Node;

EigengraspSpace::EigengraspSpace(Eigen::VectorXd origin, Eigen::MatrixXd basis, Eigen::VectorXd amplitude_min,
                                 Eigen::VectorXd amplitude_max, Eigen::VectorXd joint_lower,
                                 Eigen::VectorXd joint_upper, std::vector<std::string> names)
    : origin_(std::move(origin)),
      basis_(std::move(basis)),
      amin_(std::move(amplitude_min)),
      amax_(std::move(amplitude_max)),
      lower_(std::move(joint_lower)),
      upper_(std::move(joint_upper)),
      names_(std::move(names)) {
  const Eigen::Index d = origin_.size(), k = basis_.cols();
  if (basis_.rows() != d || lower_.size() != d || upper_.size() != d)
    throw std::invalid_argument("eigengrasp space: origin, basis rows and joint limits must all have the dofs' size");
  if (amin_.size() != k || amax_.size() != k)
    throw std::invalid_argument("eigengrasp space: one amplitude range per eigengrasp");
  if (k < 1 || k > d) throw std::invalid_argument("eigengrasp space: needs between 1 and dofs eigengrasps");
  if (!names_.empty() && static_cast<Eigen::Index>(names_.size()) != k)
    throw std::invalid_argument("eigengrasp space: one name per eigengrasp");
  if (names_.empty())
    for (Eigen::Index i = 0; i < k; ++i) names_.push_back(std::string("e").append(std::to_string(i + 1)));
  for (Eigen::Index i = 0; i < k; ++i)
    if (!(amin_[i] <= amax_[i])) throw std::invalid_argument("eigengrasp space: amplitude min above max");
  if (!origin_.allFinite() || !basis_.allFinite() || !amin_.allFinite() || !amax_.allFinite())
    throw std::invalid_argument("eigengrasp space: non-finite numbers");
  // Every posture q_m + E a of the amplitude box finite (load_eigengrasps says which joint).
  const Eigen::VectorXd reach = origin_.cwiseAbs() + basis_.cwiseAbs() * amin_.cwiseAbs().cwiseMax(amax_.cwiseAbs());
  if (!reach.allFinite() || !(amax_ - amin_).allFinite())
    throw std::invalid_argument("eigengrasp space: amplitude limits so large that postures overflow");
  // Thin QR with the basis' own column order: E = Q R, R upper triangular.
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(basis_);
  q_ = qr.householderQ() * Eigen::MatrixXd::Identity(d, k);
  r_ = qr.matrixQR().topRows(k).triangularView<Eigen::Upper>();
  // Linearly independent columns: every diagonal entry of R far from zero
  // against the columns' own size.
  const double scale = basis_.colwise().norm().maxCoeff();
  for (Eigen::Index i = 0; i < k; ++i)
    if (!(std::abs(r_(i, i)) > 1e-10 * scale))
      throw std::invalid_argument("eigengrasp space: eigengrasp " + std::to_string(i + 1) +
                                  " is (nearly) a combination of the ones before it");
}

Eigen::VectorXd EigengraspSpace::posture_unclamped(const Eigen::VectorXd& a) const {
  if (a.size() != size()) throw std::invalid_argument("eigengrasp space: wrong number of amplitudes");
  return origin_ + basis_ * a;
}

Eigen::VectorXd EigengraspSpace::posture(const Eigen::VectorXd& a) const {
  return posture_unclamped(a).cwiseMax(lower_).cwiseMin(upper_);
}

bool EigengraspSpace::within_joint_limits(const Eigen::VectorXd& q, double tolerance) const {
  for (Eigen::Index i = 0; i < q.size(); ++i)
    if (!(q[i] >= lower_[i] - tolerance && q[i] <= upper_[i] + tolerance)) return false;  // NaN: not within
  return true;
}

Eigen::VectorXd EigengraspSpace::amplitudes(const Eigen::VectorXd& q) const {
  if (q.size() != dofs()) throw std::invalid_argument("eigengrasp space: posture of the wrong size");
  const Eigen::VectorXd c = q_.transpose() * (q - origin_);
  return r_.triangularView<Eigen::Upper>().solve(c);
}

Eigen::VectorXd EigengraspSpace::clamp_amplitudes(const Eigen::VectorXd& a) const {
  return a.cwiseMax(amin_).cwiseMin(amax_);
}

Eigen::VectorXd EigengraspSpace::project(const Eigen::VectorXd& q) const { return posture(amplitudes(q)); }

void joint_limits(const model::HandModel& m, Eigen::VectorXd& lower, Eigen::VectorXd& upper) {
  lower.resize(m.dofs());
  upper.resize(m.dofs());
  for (int i = 0; i < m.dofs(); ++i) {
    const model::Joint& j = m.joints[static_cast<std::size_t>(m.dof_joints[static_cast<std::size_t>(i)])];
    lower[i] = j.lower;
    upper[i] = j.upper;
  }
}

std::string resolve_eigengrasp_file(const std::string& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) return (fs::path(path) / "eigengrasps.yaml").string();
  return path;
}

namespace {

// The dof index of a joint named in the file, or a FILE:LINE error.
int dof_of(const model::HandModel& m, const std::string& name, const Node& where) {
  const int j = m.joint_index(name);
  if (j < 0) where.fail("unknown joint '" + name + "' (design '" + m.name + "' has no such joint)");
  const int dof = m.joints[static_cast<std::size_t>(j)].dof;
  if (dof < 0 && m.joints[static_cast<std::size_t>(j)].mimic >= 0)
    where.fail("joint '" + name + "' mimics another joint: it has no posture value of its own (name its master)");
  if (dof < 0) where.fail("joint '" + name + "' is fixed: it has no posture value");
  return dof;
}

}  // namespace

EigengraspFile load_eigengrasps(const std::string& path, const model::HandModel& m) {
  EigengraspFile out;
  out.file = resolve_eigengrasp_file(path);
  const Node root = Node::load_file(out.file);
  root.expect_map({"format", "design", "origin", "eigengrasps", "desired_contacts"});
  const Node fmt = root.at("format");
  if (fmt.as_string() != "eigenhand-eigengrasps/1")
    fmt.fail("unsupported format '" + fmt.as_string() + "' (expected eigenhand-eigengrasps/1)");
  const Node dn = root.at("design");
  out.design = dn.as_string();
  if (out.design != m.name) dn.fail("eigengrasps for design '" + out.design + "', but the design is '" + m.name + "'");

  Eigen::VectorXd lower, upper;
  joint_limits(m, lower, upper);
  const int d = m.dofs();

  // Origin: every dof named exactly once, inside its limits.
  const Node on = root.at("origin");
  if (!on.is_map()) on.fail("expected a map of joint name -> angle");
  Eigen::VectorXd origin = Eigen::VectorXd::Constant(d, std::nan(""));
  for (const auto& [name, v] : on.entries()) {
    const int dof = dof_of(m, name, v);
    origin[dof] = v.as_double();
    if (origin[dof] < lower[dof] || origin[dof] > upper[dof])
      v.fail("origin of '" + name + "' lies outside the joint limits [" + pool::format_number(lower[dof]) + ", " +
             pool::format_number(upper[dof]) + "]");
  }
  for (int i = 0; i < d; ++i)
    if (std::isnan(origin[i]))
      on.fail("origin misses joint '" + m.joints[static_cast<std::size_t>(m.dof_joints[static_cast<std::size_t>(i)])].name +
              "' (name every joint)");

  // Eigengrasps: a list of {name, joints: {joint: component}, min, max, variance}.
  const Node en = root.at("eigengrasps");
  const std::vector<Node> items = en.items();
  if (items.empty()) en.fail("needs at least one eigengrasp");
  if (static_cast<int>(items.size()) > d) en.fail("more eigengrasps than the design has joints");
  const int k = static_cast<int>(items.size());
  Eigen::MatrixXd basis = Eigen::MatrixXd::Zero(d, k);
  Eigen::VectorXd amin(k), amax(k);
  std::vector<std::string> names;
  std::vector<double> variance;
  for (int i = 0; i < k; ++i) {
    const Node& e = items[static_cast<std::size_t>(i)];
    e.expect_map({"name", "joints", "min", "max", "variance"});
    const std::string name = e.at("name").as_string();
    for (const auto& seen : names)
      if (seen == name) e.at("name").fail("duplicate eigengrasp name '" + name + "'");
    names.push_back(name);
    const Node jn = e.at("joints");
    if (!jn.is_map()) jn.fail("expected a map of joint name -> component");
    for (const auto& [jname, v] : jn.entries()) basis(dof_of(m, jname, v), i) = v.as_double();
    if (!(basis.col(i).norm() > 0)) jn.fail("eigengrasp '" + name + "' is the zero vector");
    amin[i] = e.at("min").as_double();
    amax[i] = e.at("max").as_double();
    if (!(amin[i] < amax[i])) e.at("min").fail("min must be below max");
    if (const auto vn = e.get("variance")) {
      const double v = vn->as_double();
      if (v < 0 || v > 1) vn->fail("variance is a fraction in [0, 1]");
      variance.push_back(v);
    }
  }
  // Every posture of the amplitude box finite: |q_m| + sum_i |e_i| max(|a_min_i|, |a_max_i|)
  // per joint, summed eigengrasp by eigengrasp (else q_m + E a overflows to inf or NaN).
  {
    Eigen::VectorXd reach = origin.cwiseAbs();
    for (int i = 0; i < k; ++i) {
      reach += basis.col(i).cwiseAbs() * std::max(std::abs(amin[i]), std::abs(amax[i]));
      for (int j = 0; j < d; ++j)
        if (!std::isfinite(reach[j]) || (basis(j, i) != 0 && !std::isfinite(amax[i] - amin[i])))
          items[static_cast<std::size_t>(i)].fail(
              "eigengrasp '" + names[static_cast<std::size_t>(i)] + "': amplitudes in [min, max] take joint '" +
              m.joints[static_cast<std::size_t>(m.dof_joints[static_cast<std::size_t>(j)])].name +
              "' beyond any finite angle");
    }
  }
  if (!variance.empty() && static_cast<int>(variance.size()) != k)
    for (const Node& e : items)
      if (!e.has("variance")) e.fail("give `variance` for every eigengrasp or for none");
  // Linearly independent: each eigengrasp leaves the span of the ones before
  // it (R's diagonal of a QR of the first i + 1 columns, against their size).
  const double scale = basis.colwise().norm().maxCoeff();
  for (int i = 1; i < k; ++i) {
    const Eigen::HouseholderQR<Eigen::MatrixXd> qr(basis.leftCols(i + 1));
    if (!(std::abs(qr.matrixQR()(i, i)) > 1e-10 * scale))
      items[static_cast<std::size_t>(i)].fail("eigengrasp '" + names[static_cast<std::size_t>(i)] +
                                              "' is (nearly) a combination of the ones before it");
  }
  try {
    out.space = EigengraspSpace(origin, basis, amin, amax, lower, upper, names);
  } catch (const std::invalid_argument& ex) {
    en.fail(std::string(ex.what()).substr(std::string("eigengrasp space: ").size()));
  }
  out.variance = variance;

  if (const auto cn = root.get("desired_contacts")) {
    for (const Node& c : cn->items()) {
      c.expect_map({"link", "position", "normal"});
      DesiredContact dc;
      const Node ln = c.at("link");
      dc.link = m.link_index(ln.as_string());
      if (dc.link < 0) ln.fail("unknown link '" + ln.as_string() + "'");
      dc.position = c.at("position").as_vector3();
      const Node nn = c.at("normal");
      dc.normal = nn.as_vector3();
      if (std::abs(dc.normal.norm() - 1.0) > 1e-6) nn.fail("normal must be a unit vector (|n| - 1 within 1e-6)");
      dc.normal.normalize();
      dc.line = c.line();
      out.desired_contacts.push_back(dc);
    }
  }
  return out;
}

std::string render_eigengrasps(const EigengraspFile& f, const model::HandModel& m, const std::string& header) {
  std::ostringstream s;
  if (!header.empty()) {
    std::istringstream lines(header);
    for (std::string line; std::getline(lines, line);) s << "#" << (line.empty() ? "" : " ") << line << "\n";
  }
  const EigengraspSpace& e = f.space;
  auto joint_name = [&](int dof) {
    return m.joints[static_cast<std::size_t>(m.dof_joints[static_cast<std::size_t>(dof)])].name;
  };
  s << "format: eigenhand-eigengrasps/1\n";
  s << "design: " << m.name << "\n";
  s << "origin: {";
  for (int i = 0; i < e.dofs(); ++i) s << (i ? ", " : "") << joint_name(i) << ": " << pool::format_number(e.origin()[i]);
  s << "}\n";
  s << "eigengrasps:\n";
  for (int i = 0; i < e.size(); ++i) {
    s << "  - name: " << e.names()[static_cast<std::size_t>(i)] << "\n";
    s << "    joints: {";
    bool first = true;
    for (int j = 0; j < e.dofs(); ++j) {
      if (e.basis()(j, i) == 0.0) continue;
      s << (first ? "" : ", ") << joint_name(j) << ": " << pool::format_number(e.basis()(j, i));
      first = false;
    }
    s << "}\n";
    s << "    min: " << pool::format_number(e.amplitude_min()[i]) << "\n";
    s << "    max: " << pool::format_number(e.amplitude_max()[i]) << "\n";
    if (static_cast<int>(f.variance.size()) == e.size())
      s << "    variance: " << pool::format_number(f.variance[static_cast<std::size_t>(i)]) << "\n";
  }
  if (!f.desired_contacts.empty()) {
    s << "desired_contacts:\n";
    for (const DesiredContact& c : f.desired_contacts) {
      s << "  - {link: " << m.links[static_cast<std::size_t>(c.link)].name << ", position: [";
      for (int a = 0; a < 3; ++a) s << (a ? ", " : "") << pool::format_number(c.position[a]);
      s << "], normal: [";
      for (int a = 0; a < 3; ++a) s << (a ? ", " : "") << pool::format_number(c.normal[a]);
      s << "]}\n";
    }
  }
  return s.str();
}

}  // namespace eigenhand::planner
