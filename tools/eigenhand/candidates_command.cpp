// eigenhand candidates: candidate grasps of one or more objects (thesis §6.3.2,
// Figure 6.2), each closed quasistatically (Algorithm 2); writes the grasps
// as eigenhand-pool/1 pools with each grasp's closing outcome as a comment,
// a CSV of every candidate (misses included) and a per-object table in the
// form of the thesis' Table 6.1 (#G, %G, time).
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>
#include <thread>

#include "lib/model/link_shapes.hpp"
#include "lib/io/output_plan.hpp"
#include "lib/model/design_loader.hpp"
#include "lib/pool/pool_writer.hpp"
#include "tools/eigenhand/cli_common.hpp"
#include "tools/eigenhand/option_checks.hpp"
#include "tools/eigenhand/closing_options.hpp"
#include "tools/eigenhand/commands.hpp"

namespace eigenhand::cli {
namespace {
namespace fs = std::filesystem;

struct CandidatesOptions {
  ClosingOptions common;
  std::vector<std::string> objects;
  int count = 400;
  std::string output, csv;
  int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  double margin = 0.01;
  std::vector<double> approach, closing_axis;
  bool quiet = false, force = false;
};



std::string outcome_text(const sim::CandidateResult& r) {
  if (r.miss) return "miss";
  return to_string(r.closing.status);
}

const char* axis_name(int axis, int sign) {
  static const char* names[] = {"-x", "+x", "-y", "+y", "-z", "+z"};
  return names[2 * axis + (sign > 0 ? 1 : 0)];
}

std::string csv_header() {
  return "object,index,id,approach,roll,u,v,outcome,contacts,max_unbalance,final_unbalance,epsilon,actuation,advance,"
         "start_object_pose,closing_object_pose\n";
}

std::string csv_rows(const std::string& object, const std::vector<sim::CandidateResult>& rs) {
  std::ostringstream o;
  for (const auto& r : rs) {
    const auto& c = r.closing;
    o << object << "," << r.start.index << "," << object << "-" << r.start.index << ","
      << axis_name(r.start.axis, r.start.sign) << "," << r.start.roll << "," << num(r.start.u) << "," << num(r.start.v)
      << "," << outcome_text(r) << "," << (r.miss ? 0 : c.contacts.size()) << ","
      << (r.miss ? "" : num(c.max_unbalance)) << "," << (r.miss ? "" : num(c.final_unbalance)) << ","
      << (r.miss ? "" : num(c.epsilon)) << "," << (r.miss ? "" : num(c.actuation)) << "," << num(r.advance) << ",\""
      << pose_text(r.start.object_pose) << "\",\"" << pose_text(r.object_pose) << "\"\n";
  }
  return o.str();
}

std::string render_pool_text(const model::HandModel& m, const std::string& object, const std::string& object_file,
                             const std::vector<sim::CandidateResult>& rs, const std::string& command, int friction_edges) {
  pool::Pool p;
  p.design = m.name;
  p.friction_edges = friction_edges;  // the cones the closing's QPs used
  pool::PoolWriteOptions wo;
  for (const auto& r : rs) {
    if (!sim::touched(r)) continue;
    const pool::Grasp g = sim::closing_grasp(r.closing, r.object_origin, object + "-" + std::to_string(r.start.index), object);
    p.grasps.push_back(g);
    wo.grasp_comments.push_back(g.id + ": closing " + outcome_text(r) + "; max unbalance " +
                                num(r.closing.max_unbalance) + " N, final " + num(r.closing.final_unbalance) +
                                " N, epsilon " + num(r.closing.epsilon) + "; approach " +
                                axis_name(r.start.axis, r.start.sign) + " roll " + std::to_string(r.start.roll) +
                                "; object pose " + pose_text(r.object_pose));
  }
  if (p.grasps.empty()) return "";
  wo.header = "GENERATED FILE, do not edit by hand: made by\n    " + command + "\n" + "candidate grasps of " +
              object_file + " closed quasistatically (thesis Algorithm 2): every candidate\n" +
              "that touched the object, at its final posture and contacts; the comment above each grasp gives\n" +
              "its closing outcome (the pool's own analysis, `eigenhand analyze`, re-solves the final QP).";
  return pool::render_pool(p, m, wo);
}

int run_candidates(const CandidatesOptions& o, const std::string& command) {
  if (o.objects.empty()) throw std::invalid_argument("give at least one --object");
  if (o.objects.size() > 1 && !o.output.empty() && fs::path(o.output).extension() == ".yaml")
    throw std::invalid_argument("with several --object, -o names a folder (one pool per object)");
  const model::HandModel m = load_hand(o.common.design, parse_overrides(o.common.set), o.common.package_path);
  io::OutputPlan plan("candidates", o.force);
  plan_design_inputs(plan, o.common.design, m);
  for (const auto& f : o.objects) plan.input("--object", f);
  const bool one = o.objects.size() == 1;
  std::string csv_path = o.csv;
  if (csv_path.empty() && !o.output.empty())
    csv_path = one ? fs::path(o.output).replace_extension(".candidates.csv").string() : (fs::path(o.output) / "candidates.csv").string();
  if (one) {
    plan.file("--output", o.output);
  } else if (!o.output.empty()) {
    std::vector<std::string> files;
    for (const auto& f : o.objects) files.push_back(m.name + "-" + cli::object_name(f) + ".yaml");
    if (o.csv.empty()) files.push_back("candidates.csv");
    plan.folder("--output", o.output, files);
  }
  if (one || !o.csv.empty()) plan.file("--csv", csv_path);
  const std::vector<double> values = m.parameter_values();
  const sim::HandGeometry hand = sim::make_hand_geometry(m, model::load_link_meshes(m));
  sim::CandidateSettings s;
  s.count = o.count;
  s.threads = o.threads;
  s.margin = o.margin;
  s.closing = o.common.closing;
  if (!o.approach.empty()) s.approach = Eigen::Vector3d(o.approach[0], o.approach[1], o.approach[2]);
  if (!o.closing_axis.empty())
    s.closing_axis = Eigen::Vector3d(o.closing_axis[0], o.closing_axis[1], o.closing_axis[2]);
  std::string why;
  if (!s.IsValid(&why)) throw std::invalid_argument(why);
  std::vector<geometry::Mesh> meshes;
  for (const auto& f : o.objects) meshes.push_back(load_object(f, o.common.allow_open_mesh, o.common.units.metres()));

  std::ostringstream table;
  table << "design " << m.name << ", " << o.count << " candidates per object, " << s.threads << " thread(s)\n";
  table << "object      #cand  miss    #G  stable     %G  time (s)  ms/cand\n";
  std::string csv = csv_header();
  std::vector<std::pair<std::string, std::string>> pools;  // path, text
  for (std::size_t k = 0; k < o.objects.size(); ++k) {
    const std::string name = cli::object_name(o.objects[k]);
    const geometry::CollisionMesh object(meshes[k]);
    Progress progress("candidates " + name, o.quiet);
    const auto t0 = std::chrono::steady_clock::now();
    const auto rs =
        sim::run_candidates(m, values, hand, object, s, [&](std::size_t d, std::size_t t) { progress.update(d, t); });
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    progress.finish();
    int miss = 0, g = 0, stable = 0;
    for (const auto& r : rs) {
      miss += r.miss;
      g += sim::touched(r);
      stable += !r.miss && sim::is_stable(r.closing.status);
    }
    char line[160];
    std::snprintf(line, sizeof line, "%-10s %6d %5d %5d %7d %5.1f%% %9.2f %8.2f\n", name.c_str(), o.count, miss, g,
                  stable, g ? 100.0 * stable / g : 0.0, secs, 1e3 * secs / o.count);
    table << line;
    csv += csv_rows(name, rs);
    if (!o.output.empty()) {
      const std::string path =
          o.objects.size() == 1 ? o.output : (fs::path(o.output) / (m.name + "-" + name + ".yaml")).string();
      const std::string text = render_pool_text(m, name, o.objects[k], rs, command, s.closing.friction_edges);
      if (text.empty())
        std::cerr << "candidates: no candidate touched " << o.objects[k] << "; no pool written for it\n";
      else
        pools.emplace_back(path, text);
    }
  }
  // Everything rendered: now publish, all files together.
  for (const auto& [path, text] : pools) plan.put(path, text);
  if (!csv_path.empty()) plan.put(csv_path, csv);
  plan.publish();
  if (!o.quiet) {
    std::cout << table.str();
    for (const auto& pp : pools) std::cout << "wrote " << pp.first << "\n";
    if (!csv_path.empty()) std::cout << "wrote " << csv_path << "\n";
  }
  return kOk;
}

}  // namespace

Runner add_candidates_command(CLI::App& app) {
  auto o = std::make_shared<CandidatesOptions>();
  app.description(
      "Candidate grasps (thesis §6.3.2, Figure 6.2): the hand approaches each object along each axis of its bounding\n"
      "box in both directions, its closing axis aligned with each other axis, from offsets spread over the face\n"
      "(Halton points); it advances until a link is within two contact tolerances, then closes quasistatically\n"
      "(thesis Algorithm 2: tension ramp, passive adaptation, QP at every contact event, final QP at the design's\n"
      "actuator force, GWS epsilon pruning). Writes the touched candidates as an eigenhand-pool/1 pool (-o) with\n"
      "each grasp's outcome as a comment, every candidate to CSV (default: POOL with .candidates.csv), and prints\n"
      "a per-object table: #G candidates that touched the object, %G the fraction of them stable, and the time.\n"
      "Outcomes: stable, unbalanced, slip, closing_slip, closing_unbalanced, low_epsilon, no_contact, miss, ...\n"
      "Deterministic: identical files for any thread count. Exit 0, or 2 on bad input (nothing written).");
  add_closing_flags(app, o->common);
  app.add_option("--object", o->objects, "object mesh (OBJ, OFF, STL, PLY; metres unless --mesh-units/--mesh-scale), repeatable")->required();
  app.add_option("-n,--count", o->count, "candidates per object")->check(finite_in(1, 100000, ""))->capture_default_str();
  app.add_option("-o,--output", o->output, "pool to write (one object) or folder (several)");
  app.add_option("--csv", o->csv, "candidate table (CSV) to write");
  app.add_option("--threads", o->threads, "worker threads")->check(finite_in(1, 1024, ""))->capture_default_str();
  app.add_option("--margin", o->margin, "m between the hand and the box face at the start")->check(finite_above(0, 1, "m"))->capture_default_str();
  app.add_option("--approach", o->approach, "hand-frame approach axis x y z (default: inferred)")->check(finite_in(-1e3, 1e3, ""))->expected(3);
  app.add_option("--closing-axis", o->closing_axis, "hand-frame axis along which fingers oppose (default: inferred)")
      ->check(finite_in(-1e3, 1e3, ""))
      ->expected(3);
  app.add_flag("--force", o->force, "write into an existing -o folder that holds other files (only the files written are replaced)");
  app.add_flag("--quiet,-q", o->quiet, "no table, no progress");
  return [o] {
    std::string command = "eigenhand candidates";
    for (const auto& x : o->objects) command += " --object " + x;
    command += " --design " + o->common.design + " -n " + std::to_string(o->count);
    for (const auto& x : o->common.set) command += " --set " + x;
    for (const auto& x : o->common.package_path) command += " --package-path " + x;
    if (!o->common.units.units.empty()) command += " --mesh-units " + o->common.units.units;
    if (o->common.units.scale > 0) command += " --mesh-scale " + num(o->common.units.scale);
    if (!o->output.empty()) command += " -o " + o->output;
    return run_candidates(*o, command);
  };
}

}  // namespace eigenhand::cli
