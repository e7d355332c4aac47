#include "lib/render/plan_csv.hpp"

#include <fstream>
#include <map>

#include "lib/io/csv_fields.hpp"
#include "lib/io/input_error.hpp"

namespace eigenhand::render {

PlannedGrasp read_plan_csv(const std::string& path, const model::HandModel& model, int row) {
  std::ifstream in(path);
  if (!in) throw io::InputError(path, 0, "cannot read the file (check the path)");
  std::string text;
  if (!std::getline(in, text)) throw io::InputError(path, 1, "header: missing (the output of `eigenhand plan --csv`)");
  const std::vector<std::string> header = io::csv_split(text);
  std::map<std::string, std::size_t> column;
  for (std::size_t k = 0; k < header.size(); ++k) column[header[k]] = k;
  for (const char* need : {"run", "rank", "x", "y", "z", "rx", "ry", "rz", "status"})
    if (!column.count(need))
      throw io::InputError(path, 1, std::string("header: no column '") + need + "' (the output of `eigenhand plan --csv`)");
  int line = 1, seen = -1;
  std::vector<std::string> f;
  while (std::getline(in, text)) {
    ++line;
    if (io::csv_trim(text).empty()) continue;
    if (++seen == row) {
      f = io::csv_split(text);
      break;
    }
  }
  if (f.empty())
    throw io::InputError(path, line, "--row: the file has " + std::to_string(seen + 1) + " rows, no row " + std::to_string(row) +
                                         " (rows count from 0)");
  if (f.size() != header.size())
    throw io::InputError(path, line, "row: " + std::to_string(f.size()) + " fields, the header has " + std::to_string(header.size()));
  const auto number = [&](const std::string& name) {
    double v = 0;
    if (!io::csv_number(f[column.at(name)], &v)) throw io::InputError(path, line, name + ": not a number");
    return v;
  };
  PlannedGrasp out;
  out.status = f[column.at("status")];
  if (column.count("epsilon") && !f[column.at("epsilon")].empty()) out.epsilon = number("epsilon");
  if (column.count("quality") && !f[column.at("quality")].empty()) out.quality = number("quality");
  const Eigen::Vector3d t(number("x"), number("y"), number("z")), w(number("rx"), number("ry"), number("rz"));
  Eigen::Isometry3d palm = Eigen::Isometry3d::Identity();  // the palm in the object's frame
  palm.translation() = t;
  if (w.norm() > 0) palm.linear() = Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix();
  out.object_pose = palm.inverse();
  pool::Grasp& g = out.grasp;
  g.id = "run " + f[column.at("run")] + " rank " + f[column.at("rank")];
  g.object_origin = out.object_pose.translation();
  g.q = Eigen::VectorXd::Zero(model.dofs());
  for (int d = 0; d < model.dofs(); ++d) {
    const std::string name = "q_" + model.joints[static_cast<std::size_t>(model.dof_joints[static_cast<std::size_t>(d)])].name;
    if (!column.count(name))
      throw io::InputError(path, 1, "header: no column '" + name + "' (the CSV is of another design: give its --design)");
    g.q[d] = number(name);
  }
  return out;
}

}  // namespace eigenhand::render
