#include "lib/design/design_writer.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "lib/io/number_format.hpp"

namespace eigenhand::design {
namespace {
constexpr int kWrittenDigits = 12;  // significant digits of a value written into a design file
}

double written_value(double v) { return std::strtod(io::format_significant(v, kWrittenDigits).c_str(), nullptr); }

std::vector<double> written_values(const model::HandModel& m, const std::vector<double>& values) {
  std::vector<double> out = values;
  for (std::size_t i = 0; i < out.size(); ++i)
    if (out[i] != m.parameters[i].value) out[i] = written_value(out[i]);
  return out;
}

std::string design_yaml_with_values(const model::HandModel& m, const std::vector<double>& values, const std::string& header) {
  std::ifstream in(m.design_file);
  if (!in) throw std::runtime_error(m.design_file + ": cannot read the design file again");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  // Splice from the end so that earlier offsets stay valid.
  std::vector<std::size_t> order(m.parameters.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return m.parameters[a].value_offset > m.parameters[b].value_offset;
  });
  for (const std::size_t i : order) {
    const auto& p = m.parameters[i];
    if (values[i] == p.value) continue;
    if (p.value_offset < 0 || static_cast<std::size_t>(p.value_offset + p.value_length) > text.size())
      throw std::runtime_error(m.design_file + ": cannot locate the value of parameter '" + p.name + "'");
    text.replace(static_cast<std::size_t>(p.value_offset), static_cast<std::size_t>(p.value_length),
                 io::format_significant(values[i], kWrittenDigits));
  }
  return header + text;
}

std::string read_urdf_text(const model::HandModel& m) {
  std::ifstream urdf(m.urdf_file, std::ios::binary);
  if (!urdf) throw std::runtime_error(m.urdf_file + ": cannot read the URDF again");
  std::stringstream ss;
  ss << urdf.rdbuf();
  return ss.str();
}

}  // namespace eigenhand::design
