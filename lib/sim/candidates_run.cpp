#include "lib/sim/candidates_run.hpp"

#include <chrono>
#include <filesystem>
#include <stdexcept>

#include "lib/model/link_shapes.hpp"
#include "lib/io/elapsed.hpp"

namespace eigenhand::sim {
namespace {

// One object's closings, counted.
ObjectCandidates run_object(const model::HandModel& m, const std::vector<double>& values, const HandGeometry& hand,
                            const geometry::Mesh& mesh, const CandidatesRequest& r, std::size_t k) {
  ObjectCandidates out;
  out.file = r.object_files[k];
  out.name = std::filesystem::path(out.file).stem().string();
  const geometry::CollisionMesh object(mesh);
  if (r.object_begin) r.object_begin(k);
  const auto t0 = std::chrono::steady_clock::now();
  out.results = run_candidates(m, values, hand, object, r.settings, r.progress);
  out.seconds = io::seconds_since(t0);
  if (r.object_end) r.object_end(k);
  for (const auto& c : out.results)
    out.stiffness.push_back(candidate_stiffness(m, r.settings.closing.friction_edges, out.name, c));
  out.ranked = rank_candidates(out.results, out.stiffness, r.rank_by.value_or(RankBy::epsilon));
  for (const auto& c : out.results) {
    out.miss += c.miss;
    out.touched += touched(c);
    out.stable += !c.miss && is_stable(c.closing.status);
  }
  return out;
}

}  // namespace

CandidatesOutcome run_candidate_grasps(const model::HandModel& m, const CandidatesRequest& r) {
  const std::vector<double> values = m.parameter_values();
  const HandGeometry hand = make_hand_geometry(m, model::load_link_meshes(m));
  std::string why;
  if (!r.settings.IsValid(&why)) throw std::invalid_argument(why);
  if (r.top < 0) throw std::invalid_argument("top: " + std::to_string(r.top) + " is negative (give 0 for every stable candidate, or N > 0)");
  const bool ranked = r.rank_by || r.top > 0;
  const RankBy by = r.rank_by.value_or(RankBy::epsilon);
  std::vector<geometry::Mesh> meshes;
  for (const auto& f : r.object_files) meshes.push_back(load_object_mesh(f, r.object));

  CandidatesOutcome out;
  out.table = candidates_table_header(m, r.settings.count, r.settings.threads);
  out.csv = candidates_csv_header();
  std::string best;  // the ranked objects' best candidates, below the table
  for (std::size_t k = 0; k < r.object_files.size(); ++k) {
    ObjectCandidates o = run_object(m, values, hand, meshes[k], r, k);
    out.table += candidates_table_row(o.name, r.settings.count, o.miss, o.touched, o.stable, o.seconds);
    out.csv += candidates_csv_rows(o.name, o.results, o.stiffness);
    if (ranked) {
      PoolRanking pr{by, o.ranked, &o.stiffness};
      if (r.top > 0 && pr.order.size() > static_cast<std::size_t>(r.top)) pr.order.resize(static_cast<std::size_t>(r.top));
      o.pool_text = candidates_pool_text(m, o.name, o.file, o.results, r.command, r.settings.closing.friction_edges, pr);
      best += candidates_best_line(o.name, o.results, o.stiffness, o.ranked, pr.order.size(), by);
    } else {
      o.pool_text = candidates_pool_text(m, o.name, o.file, o.results, r.command, r.settings.closing.friction_edges);
    }
    out.objects.push_back(std::move(o));
  }
  out.table += best;
  return out;
}

}  // namespace eigenhand::sim
