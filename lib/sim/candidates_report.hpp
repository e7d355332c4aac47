// How candidate grasps are reported: a CSV row per candidate (misses
// included), a row of the per-object table (thesis Table 6.1: #G the
// candidates that touched the object, %G the fraction of them stable, time),
// and a pool of the touched candidates with each grasp's closing outcome as
// a comment. Numbers in shortest round-trip form.
#pragma once

#include <string>
#include <vector>

#include "lib/model/hand_model.hpp"
#include "lib/sim/candidates.hpp"

namespace eigenhand::sim {

// "-x", "+x", ..., "+z": approach along sign * box axis `axis`.
const char* axis_name(int axis, int sign);

// The stiffness quality of a candidate: the smallest eigenvalue of its grasp
// stiffness in the scaled metric, N/m (lib/stiffness, docs/stiffness.md:
// contacts 1000 N/m, tendon at constant tension), about the final QP; NaN
// for a miss or unless that QP is stable.
double candidate_stiffness(const model::HandModel& m, int friction_edges, const std::string& object,
                           const CandidateResult& r);

// What a ranking of candidates orders by, larger first.
enum class RankBy { epsilon, stiffness };
const char* to_string(RankBy by);

// The order of two stable candidates (a ranks before b): by the measure,
// larger first (NaN last); then by epsilon, larger first; then in pose order.
bool ranks_before(RankBy by, double epsilon_a, double stiffness_a, int index_a, double epsilon_b, double stiffness_b,
                  int index_b);

// The stable candidates (not a miss, closing stable), best first by `by`;
// stiffness[i] is rs[i]'s candidate_stiffness.
std::vector<std::size_t> rank_candidates(const std::vector<CandidateResult>& rs, const std::vector<double>& stiffness,
                                         RankBy by);

std::string candidates_csv_header();
// The last column, stiffness, is candidate_stiffness (stiffness[i] for rs[i]);
// empty where it is NaN.
std::string candidates_csv_rows(const std::string& object, const std::vector<CandidateResult>& rs,
                                const std::vector<double>& stiffness);

// "design NAME, N candidates per object, T thread(s)" and the column titles.
std::string candidates_table_header(const model::HandModel& m, int count, int threads);
std::string candidates_table_row(const std::string& object, int count, int miss, int touched, int stable,
                                 double seconds);

// The touched candidates as an eigenhand-pool/1 pool (empty when none
// touched), in pose order; `command` is the command line its header names.
std::string candidates_pool_text(const model::HandModel& m, const std::string& object, const std::string& object_file,
                                 const std::vector<CandidateResult>& rs, const std::string& command, int friction_edges);

// A ranked pool: the candidates `order` lists (indices into rs, best first),
// in that order, each comment giving its rank, epsilon and stiffness as well.
struct PoolRanking {
  RankBy by = RankBy::epsilon;
  std::vector<std::size_t> order;
  const std::vector<double>* stiffness = nullptr;  // per candidate, N/m
};
std::string candidates_pool_text(const model::HandModel& m, const std::string& object, const std::string& object_file,
                                 const std::vector<CandidateResult>& rs, const std::string& command, int friction_edges,
                                 const PoolRanking& ranking);

// One line per ranked object for the table: its best candidate by `by`, with
// both measures, and how many the pool keeps.
std::string candidates_best_line(const std::string& object, const std::vector<CandidateResult>& rs,
                                 const std::vector<double>& stiffness, const std::vector<std::size_t>& order,
                                 std::size_t kept, RankBy by);

}  // namespace eigenhand::sim
