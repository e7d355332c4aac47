#include "lib/validate/validation_table.hpp"

#include "lib/io/elapsed.hpp"

#include <chrono>
#include <memory>
#include <mutex>
#include <stdexcept>

#include "lib/geometry/collision.hpp"
#include "lib/model/link_shapes.hpp"
#include "lib/sim/candidates_report.hpp"
#include "lib/parallel/parallel_for.hpp"
#include "lib/validate/convex_decomposition.hpp"
#include "lib/validate/weight_loads.hpp"

namespace eigenhand::validate {
namespace {

using io::seconds_since;

// MuJoCo rollouts of the rows listed in `work`, on `threads` threads (each
// rollout is single-threaded and deterministic, so the order of work does not
// change any result).
void roll_out(const model::HandModel& m, const std::vector<double>& values, const MjcfObject& proto, const TableSettings& s,
              const std::string& phase, const std::vector<std::size_t>& work, std::vector<TableRow>& rows, int& pieces) {
  std::mutex mutex;
  parallel::parallel_for(
      work.size(), s.candidates.threads,
      [&](std::size_t i, int) {
        TableRow& row = rows[work[i]];
        try {
          MjcfObject obj;
          obj.pieces = proto.pieces;
          obj.density = proto.density;
          obj.mesh = geometry::Mesh{};  // the pieces carry the geometry
          obj.pose = row.q.object_pose;
          const MjcfExport e = export_mjcf(m, values, &obj, s.mjcf);
          {
            std::lock_guard<std::mutex> l(mutex);
            pieces = e.object_pieces;
          }
          row.r = run_rollout(e, s.rollout);
        } catch (const std::exception& ex) {
          throw std::runtime_error("validate: " + row.object + "-" + std::to_string(row.q.start.index) + ": " + ex.what());
        }
      },
      [&](std::size_t done, std::size_t total) {
        if (s.progress) s.progress(phase, done, total);
      },
      std::chrono::milliseconds(200));
}

}  // namespace

ValidationTable run_table(const model::HandModel& m, const std::vector<TableObject>& objects, const TableSettings& s) {
  std::string why;
  if (!s.candidates.IsValid(&why)) throw std::invalid_argument(why);
  const std::vector<double> values = m.parameter_values();
  const sim::HandGeometry hand = sim::make_hand_geometry(m, model::load_link_meshes(m));
  ValidationTable out;
  for (const TableObject& object : objects) {
    TableObjectResult res;
    res.name = object.name;
    MjcfObject proto;
    proto.mesh = object.mesh;
    proto.density = s.density;
    proto.pieces = std::make_shared<Decomposition>(decompose(proto.mesh, s.mjcf.decomposition));
    const geometry::CollisionMesh cm(proto.mesh);
    // The weight along each rollout direction, at the centre of mass, for
    // the loaded analysis (the quasistatic counterpart of the rollout).
    res.weight = proto.density * proto.pieces->mass.volume * s.rollout.gravity;
    sim::CandidateSettings so = s.candidates;
    set_weight_loads(res.weight, proto.pieces->mass.centroid, so.closing);
    // The approach first, timed apart: it is where both methods start (the
    // rollout begins at its end), so the analysis is timed from there too.
    const auto ta = std::chrono::steady_clock::now();
    const std::vector<sim::Approach> approaches = sim::approach_candidates(m, values, hand, cm, so);
    res.approach_seconds = seconds_since(ta);
    const std::string qs_phase = "quasistatic " + object.name;
    const auto t0 = std::chrono::steady_clock::now();
    auto rs = sim::run_candidates(
        m, values, hand, cm, so,
        [&](std::size_t d, std::size_t t) {
          if (s.progress && d < t) s.progress(qs_phase, d, t);
        },
        &approaches);
    res.quasistatic_seconds = seconds_since(t0);
    if (s.progress) s.progress(qs_phase, rs.size(), rs.size());
    const std::size_t first = out.rows.size();
    for (std::size_t i = 0; i < rs.size(); ++i) {
      TableRow row;
      row.object = object.name;
      row.touched = sim::touched(rs[i]);
      row.approach_seconds = approaches[i].seconds;
      row.q = std::move(rs[i]);
      row.stiffness = sim::candidate_stiffness(m, so.closing.friction_edges, object.name, row.q);
      out.rows.push_back(std::move(row));
    }
    std::vector<std::size_t> work;
    for (std::size_t k = first; k < out.rows.size(); ++k)
      if (out.rows[k].touched) work.push_back(k);
    const auto t1 = std::chrono::steady_clock::now();
    roll_out(m, values, proto, s, "mujoco " + object.name, work, out.rows, res.pieces);
    res.mujoco_seconds = seconds_since(t1);
    out.objects.push_back(res);
  }
  return out;
}

}  // namespace eigenhand::validate
