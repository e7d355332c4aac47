#include "lib/sweep/sweep_report.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "lib/io/number_format.hpp"
#include "lib/io/json_numbers.hpp"

namespace eigenhand::sweep {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();


std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c == '\n' ? ' ' : c);
  return q + "\"";
}

}  // namespace

SweepSummary summarize(const SweepSpec& spec, const std::vector<CellResult>& cells) {
  SweepSummary s;
  const std::size_t no = spec.objects.size();
  std::vector<int> most(no, 0);
  s.best_per_object.assign(no, -1);
  for (const auto& c : cells) {
    if (!c.ok) {
      ++s.failed;
      continue;
    }
    for (std::size_t o = 0; o < no; ++o)
      if (s.best_per_object[o] < 0 || c.objects[o].stable > most[o]) most[o] = c.objects[o].stable, s.best_per_object[o] = c.cell;
  }
  double best = -1;
  for (const auto& c : cells) {
    std::vector<double> n(no, kNaN);
    double avg = kNaN;
    if (c.ok) {
      avg = 0;
      for (std::size_t o = 0; o < no; ++o) {
        n[o] = most[o] > 0 ? static_cast<double>(c.objects[o].stable) / most[o] : 0.0;
        avg += n[o];
      }
      avg /= static_cast<double>(no);
      if (avg > best) best = avg, s.best = c.cell;
    }
    s.normalized.push_back(n);
    s.average.push_back(avg);
  }
  return s;
}

std::string sweep_csv(const SweepSpec& spec, const std::vector<CellResult>& cells, const SweepSummary& s) {
  std::ostringstream o;
  o << "cell";
  for (const auto& a : spec.axes) o << "," << a.parameter;
  o << ",object,candidates,touched,stable,normalized,status,message\n";
  for (std::size_t k = 0; k < cells.size(); ++k) {
    const CellResult& c = cells[k];
    std::string head = std::to_string(c.cell);
    for (double v : c.values) head += "," + io::format_shortest(v);
    for (std::size_t j = 0; j < spec.objects.size(); ++j) {
      o << head << "," << csv_field(spec.objects[j].name) << ",";
      if (c.ok)
        o << c.objects[j].candidates << "," << c.objects[j].touched << "," << c.objects[j].stable << ","
          << io::format_shortest(s.normalized[k][j]) << ",ok," << csv_field(c.message) << "\n";
      else
        o << ",,,,failed," << csv_field(c.message) << "\n";
    }
    o << head << ",average,,,," << (c.ok ? io::format_shortest(s.average[k]) + ",ok," : std::string(",failed,"))
      << csv_field(c.message) << "\n";
  }
  return o.str();
}

std::string sweep_json(const SweepSpec& spec, const std::vector<CellResult>& cells, const SweepSummary& s) {
  using nlohmann::ordered_json;
  auto values = [&](int cell) {
    ordered_json v = ordered_json::object();
    const auto x = spec.cell_values(cell);
    for (std::size_t k = 0; k < spec.axes.size(); ++k) v[spec.axes[k].parameter] = x[k];
    return v;
  };
  ordered_json j;
  j["format"] = "eigenhand-sweep-summary/1";
  j["spec"] = spec.file;
  j["design"] = spec.design;
  ordered_json axes = ordered_json::array();
  for (const auto& a : spec.axes) axes.push_back({{"parameter", a.parameter}, {"values", a.values}});
  j["grid"] = axes;
  ordered_json objs = ordered_json::array();
  for (const auto& o : spec.objects) objs.push_back({{"name", o.name}, {"mesh", o.mesh}, {"candidates", o.count}});
  j["objects"] = objs;
  j["cells"] = cells.size();
  j["failed_cells"] = s.failed;
  if (s.best >= 0) {
    j["best"] = {{"cell", s.best}, {"values", values(s.best)}, {"average", s.average[static_cast<std::size_t>(s.best)]}};
  } else {
    j["best"] = nullptr;
  }
  ordered_json per = ordered_json::object();
  for (std::size_t o = 0; o < spec.objects.size(); ++o) {
    const int c = s.best_per_object[o];
    if (c < 0) {
      per[spec.objects[o].name] = nullptr;
      continue;
    }
    const CellResult& r = cells[static_cast<std::size_t>(c)];
    per[spec.objects[o].name] = {{"cell", c},
                                 {"values", values(c)},
                                 {"stable", r.objects[o].stable},
                                 {"touched", r.objects[o].touched},
                                 {"candidates", r.objects[o].candidates}};
  }
  j["best_per_object"] = per;
  return io::shortest_json_numbers(j.dump(2)) + "\n";
}

std::string search_csv(const SweepSpec& spec, const SearchResult& r) {
  std::ostringstream o;
  o << "evaluation,stage";
  for (const auto& p : r.parameters) o << "," << p;
  o << ",objective,average";
  for (const auto& ob : spec.objects) o << "," << csv_field(ob.name + "_stable");
  o << ",status,message\n";
  for (std::size_t i = 0; i < r.evaluations.size(); ++i) {
    const SearchEvaluation& e = r.evaluations[i];
    o << i << "," << e.stage;
    for (double v : e.x) o << "," << io::format_shortest(v);
    o << "," << io::format_shortest(e.objective) << "," << io::format_shortest(e.average);
    for (std::size_t k = 0; k < spec.objects.size(); ++k)
      o << "," << (e.cell.ok ? std::to_string(e.cell.objects[k].stable) : std::string());
    o << "," << (e.cell.ok ? "ok" : "failed") << "," << csv_field(e.cell.message) << "\n";
  }
  return o.str();
}

std::string search_json(const SweepSpec& spec, const SearchResult& r, const SweepSummary& s) {
  using nlohmann::ordered_json;
  auto point = [&](int i) -> ordered_json {
    if (i < 0) return nullptr;
    const SearchEvaluation& e = r.evaluations[static_cast<std::size_t>(i)];
    ordered_json v = ordered_json::object();
    for (std::size_t k = 0; k < r.parameters.size(); ++k) v[r.parameters[k]] = e.x[k];
    return {{"evaluation", i}, {"stage", e.stage}, {"values", v}, {"objective", e.objective}, {"average", e.average}};
  };
  ordered_json j;
  j["format"] = "eigenhand-search/1";
  j["parameters"] = r.parameters;
  j["objective"] = spec.search ? spec.search->objective : std::string("count");
  j["evaluations"] = r.evaluations.size();
  j["nlopt"] = r.message;
  j["best_objective"] = point(r.best);
  j["best_average"] = point(r.best_average);
  if (s.best >= 0) {
    ordered_json v = ordered_json::object();
    const auto x = spec.cell_values(s.best);
    for (std::size_t k = 0; k < spec.axes.size(); ++k) v[spec.axes[k].parameter] = x[k];
    j["grid_best"] = {{"cell", s.best}, {"values", v}, {"average", s.average[static_cast<std::size_t>(s.best)]}};
  } else {
    j["grid_best"] = nullptr;
  }
  return io::shortest_json_numbers(j.dump(2)) + "\n";
}

namespace {

std::string round_trip(double v) { return io::format_round_trip(v); }

std::string cell_text(const SweepSpec& spec, int cell) {
  std::string t;
  const auto v = spec.cell_values(cell);
  for (std::size_t k = 0; k < v.size(); ++k) t += (k ? ", " : "") + spec.axes[k].parameter + " " + round_trip(v[k]);
  return t;
}

}  // namespace

std::string sweep_start_text(const SweepSpec& spec, const std::string& spec_file, int threads, int ranks) {
  int total = 0;
  for (const auto& ob : spec.objects) total += ob.count;
  std::ostringstream t;
  t << "sweep " << spec_file << ": " << spec.cells() << " cells x " << total << " candidates (" << spec.objects.size()
    << " objects), " << threads << " thread(s)" << (ranks > 0 ? " x " + std::to_string(ranks) + " ranks" : std::string())
    << "\n";
  return t.str();
}

std::string sweep_share_text(const SweepRun& run, const std::string& cells_dir, double seconds) {
  char line[64];
  std::snprintf(line, sizeof line, " in %.1f s\n", seconds);
  return "rank 0: " + std::to_string(run.computed) + " cells computed, " + std::to_string(run.resumed) + " resumed from " +
         cells_dir + line;
}

std::string sweep_summary_text(const SweepSpec& spec, const std::vector<CellResult>& cells, const SweepSummary& s) {
  std::ostringstream t;
  t << "cells: " << spec.cells() << ", failed: " << s.failed << "\n";
  if (s.best >= 0)
    t << "best overall: cell " << s.best << " (" << cell_text(spec, s.best) << "), average normalized "
      << round_trip(s.average[static_cast<std::size_t>(s.best)]) << "\n";
  for (std::size_t k = 0; k < spec.objects.size(); ++k) {
    const int c = s.best_per_object[k];
    if (c < 0) continue;
    t << "best for " << spec.objects[k].name << ": cell " << c << " (" << cell_text(spec, c) << "), "
      << cells[static_cast<std::size_t>(c)].objects[k].stable << " stable of "
      << cells[static_cast<std::size_t>(c)].objects[k].candidates << "\n";
  }
  if (spec.axes.size() == 2 && spec.axes[0].parameter == "torque_ratio" && spec.axes[1].parameter == "stiffness_ratio")
    t << "the thesis' best (§6.4.1): torque_ratio 0.6, stiffness_ratio 0.3\n";
  return t.str();
}

std::string search_evaluation_text(const SearchEvaluation& e) {
  std::ostringstream t;
  t << "search " << e.stage << " #" << e.cell.cell << ":";
  for (double v : e.x) t << " " << round_trip(v);
  t << "  objective " << round_trip(e.objective) << ", average " << round_trip(e.average) << "\n";
  return t.str();
}

std::string search_summary_text(const SearchResult& r, const SweepSummary& s) {
  if (r.best_average < 0) return "";
  const auto& b = r.evaluations[static_cast<std::size_t>(r.best_average)];
  std::ostringstream t;
  t << "search (" << r.message << "): best average " << round_trip(b.average) << " at";
  for (std::size_t k = 0; k < b.x.size(); ++k) t << " " << r.parameters[k] << " " << round_trip(b.x[k]);
  if (s.best >= 0) t << "; the grid's best cell: " << round_trip(s.average[static_cast<std::size_t>(s.best)]);
  t << "\n";
  return t.str();
}

}  // namespace eigenhand::sweep
