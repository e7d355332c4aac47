#include "lib/sim/candidates_report.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "lib/io/number_format.hpp"
#include "lib/io/pose_text.hpp"
#include "lib/pool/pool_writer.hpp"
#include "lib/sim/simulate_report.hpp"
#include "lib/stiffness/pool_stiffness.hpp"

namespace eigenhand::sim {
namespace {

std::string num(double v) { return io::format_round_trip(v); }

}  // namespace

const char* axis_name(int axis, int sign) {
  static const char* names[] = {"-x", "+x", "-y", "+y", "-z", "+z"};
  return names[2 * axis + (sign > 0 ? 1 : 0)];
}

std::string candidates_csv_header() {
  return "object,index,id,approach,roll,u,v,outcome,contacts,max_unbalance,final_unbalance,epsilon,actuation,advance,"
         "start_object_pose,closing_object_pose,stiffness\n";
}

std::string candidates_csv_rows(const model::HandModel& m, int friction_edges, const std::string& object,
                                const std::vector<CandidateResult>& rs) {
  std::ostringstream o;
  for (const auto& r : rs) {
    const auto& c = r.closing;
    double stiffness = std::numeric_limits<double>::quiet_NaN();
    if (!r.miss && c.final_qp.status == analysis::GraspStatus::stable)
      stiffness = stiffness::candidate_stiffness_quality(m, closing_grasp(c, r.object_origin, "", object), friction_edges,
                                                         c.final_qp, {}, {});
    o << object << "," << r.start.index << "," << object << "-" << r.start.index << ","
      << axis_name(r.start.axis, r.start.sign) << "," << r.start.roll << "," << num(r.start.u) << "," << num(r.start.v)
      << "," << outcome_text(r) << "," << (r.miss ? 0 : c.contacts.size()) << ","
      << (r.miss ? "" : num(c.max_unbalance)) << "," << (r.miss ? "" : num(c.final_unbalance)) << ","
      << (r.miss ? "" : num(c.epsilon)) << "," << (r.miss ? "" : num(c.actuation)) << "," << num(r.advance) << ",\""
      << io::pose_text(r.start.object_pose) << "\",\"" << io::pose_text(r.object_pose) << "\","
      << (std::isnan(stiffness) ? "" : num(stiffness)) << "\n";
  }
  return o.str();
}

std::string candidates_table_header(const model::HandModel& m, int count, int threads) {
  std::ostringstream t;
  t << "design " << m.name << ", " << count << " candidates per object, " << threads << " thread(s)\n";
  t << "object      #cand  miss    #G  stable     %G  time (s)  ms/cand\n";
  return t.str();
}

std::string candidates_table_row(const std::string& object, int count, int miss, int touched, int stable,
                                 double seconds) {
  char line[160];
  std::snprintf(line, sizeof line, "%-10s %6d %5d %5d %7d %5.1f%% %9.2f %8.2f\n", object.c_str(), count, miss, touched,
                stable, touched ? 100.0 * stable / touched : 0.0, seconds, 1e3 * seconds / count);
  return line;
}

std::string candidates_pool_text(const model::HandModel& m, const std::string& object, const std::string& object_file,
                                 const std::vector<CandidateResult>& rs, const std::string& command, int friction_edges) {
  pool::Pool p;
  p.design = m.name;
  p.friction_edges = friction_edges;  // the cones the closing's QPs used
  pool::PoolWriteOptions wo;
  for (const auto& r : rs) {
    if (!touched(r)) continue;
    const pool::Grasp g = closing_grasp(r.closing, r.object_origin, object + "-" + std::to_string(r.start.index), object);
    p.grasps.push_back(g);
    wo.grasp_comments.push_back(g.id + ": closing " + outcome_text(r) + "; max unbalance " +
                                num(r.closing.max_unbalance) + " N, final " + num(r.closing.final_unbalance) +
                                " N, epsilon " + num(r.closing.epsilon) + "; approach " +
                                axis_name(r.start.axis, r.start.sign) + " roll " + std::to_string(r.start.roll) +
                                "; object pose " + io::pose_text(r.object_pose));
  }
  if (p.grasps.empty()) return "";
  wo.header = "GENERATED FILE, do not edit by hand: made by\n    " + command + "\n" + "candidate grasps of " +
              object_file + " closed quasistatically (thesis Algorithm 2): every candidate\n" +
              "that touched the object, at its final posture and contacts; the comment above each grasp gives\n" +
              "its closing outcome (the pool's own analysis, `eigenhand analyze`, re-solves the final QP).";
  return pool::render_pool(p, m, wo);
}

}  // namespace eigenhand::sim
