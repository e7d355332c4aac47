#include "lib/stiffness/stiffness_report.hpp"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "lib/io/json_numbers.hpp"
#include "lib/io/number_format.hpp"

namespace eigenhand::stiffness {
namespace {

std::string num(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  if (std::isnan(v)) return "nan";
  return io::format_significant(v, 9);
}

// JSON has no infinity: null stands for "never" (documented in docs/stiffness.md).
nlohmann::ordered_json jnum(double v) {
  if (!std::isfinite(v)) return nullptr;
  return std::stod(io::format_significant(v, 9));
}

nlohmann::ordered_json jmatrix(const Eigen::MatrixXd& M) {
  auto rows = nlohmann::ordered_json::array();
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    auto row = nlohmann::ordered_json::array();
    for (Eigen::Index j = 0; j < M.cols(); ++j) row.push_back(jnum(M(i, j)));
    rows.push_back(row);
  }
  return rows;
}

nlohmann::ordered_json jvector(const Eigen::VectorXd& v) {
  auto a = nlohmann::ordered_json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(jnum(v[i]));
  return a;
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

const char* kAxes[6] = {"fx", "fy", "fz", "tx", "ty", "tz"};

std::string setting(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

}  // namespace

StiffnessReportContext stiffness_report_context(const std::string& design_name, const std::string& design_file,
                                                const std::string& pool_file, const ContactStiffnessSettings& contact,
                                                const StiffnessSettings& stiffness,
                                                const std::optional<double>& tendon_force) {
  StiffnessReportContext c;
  c.design_name = design_name;
  c.design_file = design_file;
  c.pool_file = pool_file;
  const bool model = contact.source == ContactStiffnessSettings::Source::soft_model;
  c.contact_stiffness = (model ? std::string("from each contact's soft_model at its equilibrium load")
                               : "k_n = " + setting(contact.normal) + " N/m") +
                        ", k_t = " + setting(contact.tangential_ratio) + " k_n, k_r = k_t e_z^2" +
                        (stiffness.geometric_terms ? "" : ", no geometric terms");
  c.tendon = (stiffness.tendon == TendonModel::locked ? "locked, " + setting(stiffness.tendon_stiffness) + " N/m"
                                                      : std::string("constant tension")) +
             (tendon_force ? ", equilibrium at " + setting(*tendon_force) + " N" : ", equilibrium tensions free");
  return c;
}

std::string render_stiffness_table(const StiffnessReportContext& c, const pool::Pool& p,
                                   const std::vector<GraspStiffnessResult>& r) {
  std::ostringstream o;
  o << "design " << c.design_name << " (" << c.design_file << "), pool " << c.pool_file << ", " << p.grasps.size()
    << " grasps; contacts: " << c.contact_stiffness << "; tendon: " << c.tendon << "\n"
    << "min eig: smallest eigenvalue of K in the metric (f, tau/rho) per (v, rho w), N/m; slip: largest wrench along\n"
    << "each axis (both signs) before a contact leaves its friction cone, N (fx fy fz) and N m (tx ty tz)\n";
  char line[640];
  std::snprintf(line, sizeof line, "%-24s %-12s %-10s %12s %4s %10s %10s %10s %10s %10s %10s\n", "grasp", "object",
                "status", "min_eig", "rank", "slip_fx", "slip_fy", "slip_fz", "slip_tx", "slip_ty", "slip_tz");
  o << line;
  for (std::size_t i = 0; i < r.size(); ++i) {
    const GraspStiffnessResult& e = r[i];
    if (!e.analysed) {
      std::snprintf(line, sizeof line, "%-24s %-12s %-10s %12s %4s\n", p.grasps[i].id.c_str(), p.grasps[i].object.c_str(),
                    analysis::to_string(e.equilibrium.status), "-", "-");
      o << line;
      continue;
    }
    std::snprintf(line, sizeof line, "%-24s %-12s %-10s %12.4g %4d %10.3g %10.3g %10.3g %10.3g %10.3g %10.3g\n",
                  p.grasps[i].id.c_str(), p.grasps[i].object.c_str(), analysis::to_string(e.equilibrium.status),
                  e.quality.min_eigenvalue, e.quality.rank, e.quality.slip(0), e.quality.slip(1), e.quality.slip(2),
                  e.quality.slip(3), e.quality.slip(4), e.quality.slip(5));
    o << line;
  }
  return o.str();
}

std::string render_stiffness_csv(const pool::Pool& p, const std::vector<GraspStiffnessResult>& r) {
  std::ostringstream o;
  o << "id,object,status,min_eigenvalue,rank,asymmetry,rho";
  for (const char* a : kAxes) o << ",slip_" << a;
  o << "\n";
  for (std::size_t i = 0; i < r.size(); ++i) {
    const GraspStiffnessResult& e = r[i];
    o << csv_field(p.grasps[i].id) << "," << csv_field(p.grasps[i].object) << ","
      << analysis::to_string(e.equilibrium.status);
    if (!e.analysed) {
      o << ",,,," << num(e.rho) << ",,,,,,\n";
      continue;
    }
    o << "," << num(e.quality.min_eigenvalue) << "," << e.quality.rank << "," << num(e.stiffness.asymmetry) << ","
      << num(e.rho);
    for (int k = 0; k < 6; ++k) o << "," << num(e.quality.slip(k));
    o << "\n";
  }
  return o.str();
}

std::string render_stiffness_json(const StiffnessReportContext& c, const pool::Pool& p,
                                  const std::vector<GraspStiffnessResult>& r) {
  nlohmann::ordered_json j;
  j["format"] = "eigenhand-stiffness/1";
  j["design"] = c.design_name;
  j["pool"] = c.pool_file;
  j["contact_stiffness"] = c.contact_stiffness;
  j["tendon"] = c.tendon;
  j["units"] =
      "K: N/m (force per translation), N (force per rotation, torque per translation), N m/rad (torque per "
      "rotation); base frame, wrenches about the grasp's object_origin; scaled quantities use (f, tau/rho) and "
      "(v, rho w); null stands for infinity";
  auto grasps = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < r.size(); ++i) {
    const GraspStiffnessResult& e = r[i];
    nlohmann::ordered_json g;
    g["id"] = p.grasps[i].id;
    g["object"] = p.grasps[i].object;
    g["status"] = analysis::to_string(e.equilibrium.status);
    g["rho"] = jnum(e.rho);
    if (e.analysed) {
      const GraspStiffness& k = e.stiffness;
      g["min_eigenvalue"] = jnum(e.quality.min_eigenvalue);
      g["rank"] = k.rank;
      g["asymmetry"] = jnum(k.asymmetry);
      g["hand_rank"] = k.hand_rank;
      g["free_dofs"] = static_cast<int>(k.free_dofs.size());
      g["K"] = jmatrix(k.K);
      g["compliance"] = jmatrix(k.C);
      g["eigenvalues"] = jvector(k.eigenvalues);
      g["eigenvectors"] = jmatrix(k.eigenvectors);
      nlohmann::ordered_json slip;
      for (int a = 0; a < 6; ++a)
        slip[kAxes[a]] = {jnum(e.quality.slip_plus[static_cast<std::size_t>(a)]),
                          jnum(e.quality.slip_minus[static_cast<std::size_t>(a)])};
      g["slip_wrench"] = slip;
      auto cs = nlohmann::ordered_json::array();
      for (const ContactStiffness& s : k.contacts)
        cs.push_back({{"normal", jnum(s.normal)}, {"tangential", jnum(s.tangential)}, {"torsional", jnum(s.torsional)}});
      g["contacts"] = cs;
      g["internal_dimension"] = k.internal_dimension;
      g["controllable_internal_forces"] = jmatrix(k.internal_forces);
      g["rigid_body_motions"] = jmatrix(k.rigid_motions);
      g["motion_per_input"] = jmatrix(k.motion_per_input);
      g["wrench_per_input"] = jmatrix(k.wrench_per_input);
      g["force_per_input"] = jmatrix(k.force_per_input);
      g["kinematic_manipulability"] = {{"axes", jmatrix(k.kinematic.axes)}, {"semi_axes", jvector(k.kinematic.lengths)}};
      g["force_manipulability"] = {{"axes", jmatrix(k.force.axes)}, {"semi_axes", jvector(k.force.lengths)}};
    }
    grasps.push_back(g);
  }
  j["grasps"] = grasps;
  return io::shortest_json_numbers(j.dump(2)) + "\n";
}

}  // namespace eigenhand::stiffness
