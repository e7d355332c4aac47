#include "lib/planner/plan_report.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "lib/io/number_format.hpp"
#include "lib/pool/pool_writer.hpp"

namespace eigenhand::planner {
namespace {

std::string num(double v) { return io::format_round_trip(v); }

std::string fixed(double v, int digits) { return io::format_fixed(v, digits); }

std::string general(double v) { return io::format_significant(v, 6); }

void run_table(std::ostringstream& table, const PlanRun& pr, int run) {
  const PlanResult& r = pr.result;
  const auto& c = r.annealing.counters;
  table << "run " << run + 1 << " (seed " << pr.seed << "): " << to_string(r.annealing.status) << ", " << c.iterations
        << " iterations, " << c.illegal << " illegal states redrawn, " << c.stuck << " stuck iterations, annealing "
        << fixed(r.anneal_seconds, 2) << " s (" << fixed(1e6 * r.anneal_seconds / std::max<long>(1, c.iterations), 1)
        << " us/iteration), closing " << fixed(r.closing_seconds, 2) << " s\n";
  if (r.annealing.status != AnnealStatus::finished) table << "  " << r.annealing.message << "\n";
  table << "  rank  quality Q  status              contacts  epsilon   form-closed\n";
  for (const PlannedGrasp& g : r.grasps) {
    char line[160];
    std::snprintf(line, sizeof line, "  %4d  %9.4f  %-18s  %8zu  %-8s  %s\n", g.rank, g.quality,
                  sim::to_string(g.closing.status), g.closing.contacts.size(),
                  g.closing.contacts.empty() ? "-" : general(g.gws.epsilon).c_str(), g.form_closed ? "yes" : "no");
    table << line;
  }
  table << "  form-closed: " << r.form_closed << " of " << r.grasps.size() << "\n";
}

}  // namespace

std::string contact_links(const model::HandModel& model, const std::vector<pool::Contact>& contacts) {
  std::vector<bool> touching(model.links.size(), false);
  for (const pool::Contact& c : contacts) touching[static_cast<std::size_t>(c.link)] = true;
  std::string out;
  for (std::size_t l = 0; l < touching.size(); ++l)
    if (touching[l]) out += (out.empty() ? "" : " ") + model.links[l].name;
  return out;
}

std::string plan_table(const model::HandModel& m, const EigengraspFile& eg, const PlanRequest& r, const PlanOutcome& o,
                       const PlanReportContext& c) {
  std::ostringstream table;
  table << "eigenhand plan: design " << m.name << ", object " << c.object_name << " (" << c.object_file << "), "
        << eg.space.size() << " eigengrasps, " << to_string(r.settings.energy) << " energy, " << r.settings.annealing.iterations
        << " iterations, best " << r.settings.annealing.best_count << ", " << r.runs << " run(s)\n";
  for (std::size_t k = 0; k < o.runs.size(); ++k) run_table(table, o.runs[k], static_cast<int>(k));
  table << "form-closed grasps of the " << r.settings.annealing.best_count << " best pre-grasps: mean " << fixed(o.mean, 1) << ", SD "
        << fixed(o.sd, 1) << " over " << r.runs << " run(s) (the thesis' Table 4.1); annealing "
        << fixed(o.anneal_seconds, 1) << " s, closing " << fixed(o.closing_seconds, 1) << " s in all\n";
  return table.str();
}

std::string plan_csv(const model::HandModel& m, const EigengraspFile& eg, const PlanOutcome& o) {
  std::ostringstream csv;
  csv << "run,seed,rank,quality,x,y,z,rx,ry,rz";
  for (const auto& name : eg.space.names()) csv << "," << name;
  csv << ",status,contacts,epsilon,form_closed";
  for (const int j : m.dof_joints) csv << ",q_" << m.joints[j].name;  // the posture where the closing ended
  csv << ",contact_links\n";
  for (std::size_t k = 0; k < o.runs.size(); ++k)
    for (const PlannedGrasp& g : o.runs[k].result.grasps) {
      csv << k + 1 << "," << o.runs[k].seed << "," << g.rank << "," << num(g.quality);
      for (Eigen::Index i = 0; i < g.state.size(); ++i) csv << "," << num(g.state[i]);
      csv << "," << sim::to_string(g.closing.status) << "," << g.closing.contacts.size() << ","
          << (g.closing.contacts.empty() ? "" : num(g.gws.epsilon)) << "," << (g.form_closed ? 1 : 0);
      for (Eigen::Index i = 0; i < g.closing.q.size(); ++i) csv << "," << num(g.closing.q[i]);
      csv << "," << contact_links(m, g.closing.contacts) << "\n";
    }
  return csv.str();
}

std::string plan_trace_csv(const PlanOutcome& o) {
  std::ostringstream trace;
  trace << "run,seed,iteration,best_quality,current_quality,generating_temperature,acceptance_temperature\n";
  for (std::size_t k = 0; k < o.runs.size(); ++k)
    for (const AnnealTracePoint& t : o.runs[k].result.annealing.trace)
      trace << k + 1 << "," << o.runs[k].seed << "," << t.iteration << "," << num(-t.best_energy) << ","
            << num(-t.current_energy) << "," << num(t.generating_temperature) << "," << num(t.acceptance_temperature)
            << "\n";
  return trace.str();
}

std::string plan_pool_text(const model::HandModel& m, const PlanRequest& r, const PlanOutcome& o,
                           const PlanReportContext& c) {
  if (o.pool.grasps.empty()) return "";
  pool::Pool p = o.pool;
  p.file = c.output;
  pool::PoolWriteOptions wo;
  for (const PlanRun& run : o.runs)
    for (const PlannedGrasp& g : run.result.grasps)
      if (g.form_closed)
        wo.grasp_comments.push_back(g.grasp.id + ": pre-grasp quality Q " + general(g.quality) + ", closing " +
                                    sim::to_string(g.closing.status) + ", GWS epsilon " + general(g.gws.epsilon));
  wo.header = "GENERATED FILE, do not edit by hand: made by\n    eigenhand plan --design " + c.design_arg +
              " --object " + c.object_file + " --iterations " + std::to_string(r.settings.annealing.iterations) + " --seed " +
              std::to_string(r.seed) + " --runs " + std::to_string(r.runs) + " -o " + c.output +
              "\nthe form-closed grasps from closing the " + std::to_string(r.settings.annealing.best_count) +
              " best distinct pre-grasps of eigengrasp annealing (thesis ch. 4) with the contact energy (4.5)-(4.6).";
  return pool::render_pool(p, m, wo);
}

}  // namespace eigenhand::planner
