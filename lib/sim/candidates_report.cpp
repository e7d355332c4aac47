#include "lib/sim/candidates_report.hpp"

#include <algorithm>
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

double candidate_stiffness(const model::HandModel& m, int friction_edges, const std::string& object,
                           const CandidateResult& r) {
  const auto& c = r.closing;
  if (r.miss || c.final_qp.status != analysis::GraspStatus::stable) return std::numeric_limits<double>::quiet_NaN();
  return stiffness::candidate_stiffness_quality(m, closing_grasp(c, r.object_origin, "", object), friction_edges,
                                                c.final_qp, {}, {});
}

const char* to_string(RankBy by) { return by == RankBy::stiffness ? "stiffness" : "epsilon"; }

bool ranks_before(RankBy by, double epsilon_a, double stiffness_a, int index_a, double epsilon_b, double stiffness_b,
                  int index_b) {
  // NaN (no measure) ranks below every number.
  auto key = [](double v) { return std::isnan(v) ? -std::numeric_limits<double>::infinity() : v; };
  if (by == RankBy::stiffness && key(stiffness_a) != key(stiffness_b)) return key(stiffness_a) > key(stiffness_b);
  if (key(epsilon_a) != key(epsilon_b)) return key(epsilon_a) > key(epsilon_b);
  return index_a < index_b;
}

std::vector<std::size_t> rank_candidates(const std::vector<CandidateResult>& rs, const std::vector<double>& stiffness,
                                         RankBy by) {
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < rs.size(); ++i)
    if (!rs[i].miss && is_stable(rs[i].closing.status)) order.push_back(i);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return ranks_before(by, rs[a].closing.epsilon, stiffness[a], rs[a].start.index, rs[b].closing.epsilon, stiffness[b],
                        rs[b].start.index);
  });
  return order;
}

std::string candidates_csv_rows(const std::string& object, const std::vector<CandidateResult>& rs,
                                const std::vector<double>& stiffness) {
  std::ostringstream o;
  for (std::size_t i = 0; i < rs.size(); ++i) {
    const CandidateResult& r = rs[i];
    const auto& c = r.closing;
    o << object << "," << r.start.index << "," << object << "-" << r.start.index << ","
      << axis_name(r.start.axis, r.start.sign) << "," << r.start.roll << "," << num(r.start.u) << "," << num(r.start.v)
      << "," << outcome_text(r) << "," << (r.miss ? 0 : c.contacts.size()) << ","
      << (r.miss ? "" : num(c.max_unbalance)) << "," << (r.miss ? "" : num(c.final_unbalance)) << ","
      << (r.miss ? "" : num(c.epsilon)) << "," << (r.miss ? "" : num(c.actuation)) << "," << num(r.advance) << ",\""
      << io::pose_text(r.start.object_pose) << "\",\"" << io::pose_text(r.object_pose) << "\","
      << (std::isnan(stiffness[i]) ? "" : num(stiffness[i])) << "\n";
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

namespace {

std::string closing_comment(const std::string& id, const CandidateResult& r) {
  return id + ": closing " + outcome_text(r) + "; max unbalance " + num(r.closing.max_unbalance) + " N, final " +
         num(r.closing.final_unbalance) + " N, epsilon " + num(r.closing.epsilon) + "; approach " +
         axis_name(r.start.axis, r.start.sign) + " roll " + std::to_string(r.start.roll) + "; object pose " +
         io::pose_text(r.object_pose);
}

std::string pool_text(const model::HandModel& m, const std::string& object, const std::string& object_file,
                      const std::vector<CandidateResult>& rs, const std::string& command, int friction_edges,
                      const std::vector<std::size_t>& order, const PoolRanking* ranking) {
  pool::Pool p;
  p.design = m.name;
  p.friction_edges = friction_edges;  // the cones the closing's QPs used
  pool::PoolWriteOptions wo;
  for (std::size_t k = 0; k < order.size(); ++k) {
    const CandidateResult& r = rs[order[k]];
    const pool::Grasp g = closing_grasp(r.closing, r.object_origin, object + "-" + std::to_string(r.start.index), object);
    p.grasps.push_back(g);
    std::string comment = closing_comment(g.id, r);
    if (ranking) {
      const double s = (*ranking->stiffness)[order[k]];
      comment += "; rank " + std::to_string(k + 1) + " by " + to_string(ranking->by) + ", stiffness " +
                 (std::isnan(s) ? std::string("none") : num(s) + " N/m");
    }
    wo.grasp_comments.push_back(comment);
  }
  if (p.grasps.empty()) return "";
  wo.header = "GENERATED FILE, do not edit by hand: made by\n    " + command + "\n" + "candidate grasps of " +
              object_file + " closed quasistatically (thesis Algorithm 2): " +
              (ranking ? "the stable candidates kept, best first by " + std::string(to_string(ranking->by)) +
                             ",\nat their final postures and contacts"
                       : std::string("every candidate\nthat touched the object, at its final posture and contacts")) +
              "; the comment above each grasp gives\n" +
              "its closing outcome (the pool's own analysis, `eigenhand analyze`, re-solves the final QP).";
  return pool::render_pool(p, m, wo);
}

}  // namespace

std::string candidates_pool_text(const model::HandModel& m, const std::string& object, const std::string& object_file,
                                 const std::vector<CandidateResult>& rs, const std::string& command, int friction_edges) {
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < rs.size(); ++i)
    if (touched(rs[i])) order.push_back(i);
  return pool_text(m, object, object_file, rs, command, friction_edges, order, nullptr);
}

std::string candidates_pool_text(const model::HandModel& m, const std::string& object, const std::string& object_file,
                                 const std::vector<CandidateResult>& rs, const std::string& command, int friction_edges,
                                 const PoolRanking& ranking) {
  return pool_text(m, object, object_file, rs, command, friction_edges, ranking.order, &ranking);
}

std::string candidates_best_line(const std::string& object, const std::vector<CandidateResult>& rs,
                                 const std::vector<double>& stiffness, const std::vector<std::size_t>& order,
                                 std::size_t kept, RankBy by) {
  std::ostringstream o;
  o << object << ": " << order.size() << " stable, " << kept << " kept, best by " << to_string(by) << ": ";
  if (order.empty()) return o.str() + "none\n";
  const CandidateResult& r = rs[order[0]];
  const double s = stiffness[order[0]];
  o << object << "-" << r.start.index << " (epsilon " << num(r.closing.epsilon) << ", stiffness "
    << (std::isnan(s) ? std::string("none") : num(s) + " N/m") << ")\n";
  return o.str();
}

}  // namespace eigenhand::sim
