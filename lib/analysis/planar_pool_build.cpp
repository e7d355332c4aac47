#include "lib/analysis/planar_pool_build.hpp"

#include <cstdio>
#include <set>
#include <sstream>
#include <stdexcept>

#include "lib/analysis/form_closure.hpp"
#include "lib/blocks/grasp_blocks.hpp"
#include "lib/io/atomic_file.hpp"
#include "lib/io/input_error.hpp"
#include "lib/io/number_format.hpp"
#include "lib/io/output_plan.hpp"
#include "lib/pool/planar_builder.hpp"
#include "lib/pool/pool_writer.hpp"
#include "lib/pool/transpose.hpp"

namespace eigenhand::analysis {
namespace {

std::string describe(const pool::PlanarGrasp& g) {
  std::string s = g.pinch ? "fingertip pinch" : "envelope";
  s += g.palm ? ", palm contact" : ", no palm contact";
  s += ", " + std::to_string(g.grasp.contacts.size()) + " contacts";
  return s;
}

struct Building {
  Building(const model::HandModel& model, const BuildPlanarRequest& request)
      : m(model), r(request), tmap(r.transpose ? pool::transpose_map(m) : pool::TransposeMap{}),
        act(model::resolve_actuation(m, m.parameter_values())) {}
  const model::HandModel& m;
  const BuildPlanarRequest& r;
  const pool::TransposeMap tmap;
  const model::ResolvedActuation act;
  blocks::GraspBlocks blocks;
  BuildPlanarOutcome out;
  pool::PoolWriteOptions wo;
  std::ostringstream rejected, open;

  // Whether grasp g is form-closed; its least residual in *residual.
  bool form_closed(const pool::Grasp& g, double* residual) {
    blocks::build_grasp_blocks(m, act, g, r.friction_edges, blocks);
    return equilibrium_feasible(m, blocks, residual);
  }

  void keep_closed(const pool::PlanarObjects& objects, const std::vector<pool::PlanarGrasp>& built) {
    for (const pool::PlanarGrasp& g : built) {
      const std::string where = objects.file + ":" + std::to_string(g.line) + ": " + g.grasp.id;
      if (!g.closed) {
        ++out.rejected;
        rejected << "  " << where << ": " << g.reason << "\n";
        continue;
      }
      double residual = 0;
      const bool closed = form_closed(g.grasp, &residual);
      if (!closed) {
        ++out.open;
        open << "  " << where << ": " << describe(g) << "; least ||W G y|| with sum(nu) = 1 is " << residual_text(residual)
             << "\n";
        if (!r.keep_all) continue;
      }
      (g.pinch ? out.pinches : out.envelopes) += 1;
      out.palm += g.palm;
      out.pool.grasps.push_back(g.grasp);
      wo.grasp_comments.push_back(g.grasp.id + ": " + describe(g) + "; " + (closed ? "form-closed" : "NOT form-closed") +
                                  " (residual " + residual_text(residual) + "); placement " + objects.file + ":" +
                                  std::to_string(g.line));
    }
    out.kept = static_cast<int>(out.pool.grasps.size());
  }

  void add_transposes(const pool::PlanarObjects& objects) {
    std::set<std::string> ids;
    for (const auto& g : out.pool.grasps) ids.insert(g.id);
    for (int i = 0; i < out.kept; ++i) {
      const pool::Grasp& g = out.pool.grasps[static_cast<std::size_t>(i)];
      pool::Grasp t = pool::transpose_grasp(tmap, g);
      if (!ids.insert(t.id).second)
        throw io::InputError(objects.file, g.line, "the transpose of '" + g.id + "' would reuse the id '" + t.id + "'");
      double residual = 0;
      if (!form_closed(t, &residual)) ++out.transposed_open;
      wo.grasp_comments.push_back(t.id + ": transpose of " + g.id + " (residual " + residual_text(residual) + ")");
      out.pool.grasps.push_back(std::move(t));
    }
  }

  std::string report(const pool::PlanarObjects& objects) const {
    std::ostringstream t;
    t << "pool build-planar: " << out.placements << " placements of " << objects.objects.size() << " objects in "
      << objects.file << "\n";
    t << "closings rejected (dropped): " << out.rejected << "\n" << rejected.str();
    t << "not form-closed (" << (r.keep_all ? "kept, --keep-all" : "dropped") << "): " << out.open << "\n" << open.str();
    t << "kept: " << out.kept << " grasps (" << out.pinches << " fingertip pinches, " << out.envelopes << " envelopes; "
      << out.palm << " with palm contact)\n";
    if (r.transpose)
      t << "transposes added: " << out.kept << " (" << out.transposed_open << " of them not form-closed), "
        << out.pool.grasps.size() << " grasps in all\n";
    return t.str();
  }

  std::string header() const {
    return "GENERATED FILE, do not edit by hand: made by\n"
           "    eigenhand pool build-planar --design " + r.design_arg + " --objects " + r.objects_file + " -o " + r.output +
           (r.transpose ? " --transpose" : "") + (r.keep_all ? " --keep-all" : "") + "\n" +
           "from the planar objects in " + r.objects_file + " (deterministic: the same input gives the same bytes).\n" +
           "Each grasp closes the fingers link by link on one placement (lib/pool/planar_builder.hpp);\n" +
           "positions and normals are in the frame of the contact's link, object_origin is the object's\n" +
           "centre in the base frame. " + std::to_string(out.kept) + " grasps" +
           (r.keep_all ? "" : ", all form-closed (lib/analysis/form_closure.hpp)") +
           (r.transpose ? ", plus their transposes" : "") + ".";
  }
};

// The file must read back as it was meant (anything else is our bug):
// checked on a temporary copy beside the output.
void check_read_back(const model::HandModel& m, const BuildPlanarRequest& r, const BuildPlanarOutcome& out) {
  const std::string check = io::write_temporary(io::resolve_output_path(r.output), out.text);
  try {
    pool::PoolLoadOptions load;
    load.check_geometry = r.check_geometry;
    const pool::Pool back = pool::load_pool(check, m, load);
    if (back.grasps.size() != out.pool.grasps.size()) throw std::runtime_error("grasp count differs");
  } catch (const std::exception& e) {
    io::remove_temporary(check);
    throw std::runtime_error(std::string("the pool would not read back (nothing written): ") + e.what());
  }
  io::remove_temporary(check);
}

}  // namespace

std::string residual_text(double r) {
  if (r < 1e-12) return "< 1e-12";  // rounding noise: not worth printing digits that vary by platform
  return io::format_significant(r, 3);
}

BuildPlanarOutcome run_build_planar(const model::HandModel& m, const BuildPlanarRequest& r) {
  const pool::PlanarObjects objects = pool::load_planar_objects(r.objects_file);
  const std::vector<pool::PlanarGrasp> built = pool::build_planar_grasps(m, objects);
  Building b(m, r);
  b.out.placements = static_cast<int>(built.size());
  b.out.pool.file = r.output;
  b.out.pool.design = m.name;
  b.out.pool.friction_edges = r.friction_edges;
  b.keep_closed(objects, built);
  if (r.transpose) b.add_transposes(objects);
  b.out.report = b.report(objects);
  if (b.out.pool.grasps.empty()) {
    if (r.refused) r.refused(b.out.report);
    throw io::InputError(objects.file, 0, "no grasp left to write; nothing written");
  }
  b.wo.header = b.header();
  b.out.text = pool::render_pool(b.out.pool, m, b.wo);
  check_read_back(m, r, b.out);
  return std::move(b.out);
}

}  // namespace eigenhand::analysis
