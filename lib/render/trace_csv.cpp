#include "lib/render/trace_csv.hpp"

#include <fstream>

#include "lib/io/csv_fields.hpp"
#include "lib/io/input_error.hpp"

namespace eigenhand::render {

std::vector<TraceRow> read_trace_csv(const std::string& path, const model::HandModel& model) {
  std::ifstream in(path);
  if (!in) throw io::InputError(path, 0, "cannot read the file (check the path)");
  std::string text;
  if (!std::getline(in, text)) throw io::InputError(path, 1, "header: missing (the output of `eigenhand simulate --trace`)");
  const std::vector<std::string> header = io::csv_split(text);
  static const char* fixed[] = {"step", "actuation", "tension", "contacts"};
  for (std::size_t k = 0; k < 4; ++k)
    if (header.size() <= k || header[k] != fixed[k])
      throw io::InputError(path, 1, std::string("header: column ") + std::to_string(k + 1) + " must be '" + fixed[k] +
                                        "' (the output of `eigenhand simulate --trace`)");
  std::vector<int> dof_of_column;
  for (std::size_t k = 4; k < header.size(); ++k) {
    const int j = model.joint_index(header[k]);
    if (j < 0 || model.joints[static_cast<std::size_t>(j)].dof < 0)
      throw io::InputError(path, 1, "header: '" + header[k] + "' is no moving joint of design '" + model.name +
                                        "' (give the design the trace was made with)");
    dof_of_column.push_back(model.joints[static_cast<std::size_t>(j)].dof);
  }
  std::vector<TraceRow> rows;
  int line = 1;
  while (std::getline(in, text)) {
    ++line;
    if (io::csv_trim(text).empty()) continue;
    const std::vector<std::string> f = io::csv_split(text);
    if (f.size() != header.size())
      throw io::InputError(path, line, "row: " + std::to_string(f.size()) + " fields, the header has " +
                                           std::to_string(header.size()));
    TraceRow r;
    double contacts = 0;
    if (!io::csv_number(f[1], &r.actuation)) throw io::InputError(path, line, "actuation: not a number");
    if (!io::csv_number(f[3], &contacts) || contacts < 0) throw io::InputError(path, line, "contacts: not a count");
    r.contacts = static_cast<int>(contacts);
    r.q = Eigen::VectorXd::Zero(model.dofs());
    for (std::size_t k = 4; k < f.size(); ++k)
      if (!io::csv_number(f[k], &r.q[dof_of_column[k - 4]]))
        throw io::InputError(path, line, header[k] + ": not a number");
    rows.push_back(std::move(r));
  }
  if (rows.empty()) throw io::InputError(path, line, "no rows (the closing recorded no step)");
  return rows;
}

std::vector<TraceRow> thin_trace(const std::vector<TraceRow>& rows, std::size_t count) {
  if (rows.size() <= count || count < 2) return rows;
  std::vector<TraceRow> out;
  for (std::size_t k = 0; k < count; ++k) out.push_back(rows[k * (rows.size() - 1) / (count - 1)]);
  return out;
}

}  // namespace eigenhand::render
