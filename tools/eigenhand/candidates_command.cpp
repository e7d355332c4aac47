// eigenhand candidates: candidate grasps of one or more objects (thesis §6.3.2,
// Figure 6.2), each closed quasistatically (Algorithm 2); writes the grasps
// as eigenhand-pool/1 pools with each grasp's closing outcome as a comment,
// a CSV of every candidate (misses included) and a per-object table in the
// form of the thesis' Table 6.1 (#G, %G, time).
#include <filesystem>
#include <iostream>
#include <memory>
#include <thread>

#include "lib/io/output_plan.hpp"
#include "lib/model/design_loader.hpp"
#include "lib/sim/candidates_run.hpp"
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
  std::string rank_by;  // empty: no ranking (every touched candidate, pose order)
  int top = 0;          // 0: every stable candidate of a ranked pool
  bool quiet = false, force = false;
};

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
  sim::CandidatesRequest req;
  req.object_files = o.objects;
  req.object = object_mesh_options(o.common.allow_open_mesh, o.common.units.metres());
  req.command = command;
  if (o.rank_by == "stiffness") req.rank_by = sim::RankBy::stiffness;
  else if (o.rank_by == "epsilon") req.rank_by = sim::RankBy::epsilon;
  req.top = o.top;
  sim::CandidateSettings& s = req.settings;
  s.count = o.count;
  s.threads = o.threads;
  s.margin = o.margin;
  s.closing = o.common.closing;
  if (!o.approach.empty()) s.approach = Eigen::Vector3d(o.approach[0], o.approach[1], o.approach[2]);
  if (!o.closing_axis.empty())
    s.closing_axis = Eigen::Vector3d(o.closing_axis[0], o.closing_axis[1], o.closing_axis[2]);
  std::unique_ptr<Progress> progress;
  req.object_begin = [&](std::size_t k) { progress = std::make_unique<Progress>("candidates " + object_name(o.objects[k]), o.quiet); };
  req.progress = [&](std::size_t d, std::size_t t) { progress->update(d, t); };
  req.object_end = [&](std::size_t) { progress->finish(); };
  const sim::CandidatesOutcome out = sim::run_candidate_grasps(m, req);

  std::vector<std::pair<std::string, std::string>> pools;  // path, text
  if (!o.output.empty())
    for (const sim::ObjectCandidates& c : out.objects) {
      const std::string path = one ? o.output : (fs::path(o.output) / (m.name + "-" + c.name + ".yaml")).string();
      if (c.pool_text.empty())
        std::cerr << "candidates: no candidate " << (req.rank_by || req.top > 0 ? "closed stable on " : "touched ")
                  << c.file << "; no pool written for it\n";
      else
        pools.emplace_back(path, c.pool_text);
    }
  // Everything rendered: now publish, all files together.
  for (const auto& [path, text] : pools) plan.put(path, text);
  if (!csv_path.empty()) plan.put(csv_path, out.csv);
  plan.publish();
  if (!o.quiet) {
    std::cout << out.table;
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
      "--rank-by epsilon|stiffness (or --top N, by epsilon unless --rank-by says otherwise): each pool holds only the\n"
      "stable candidates, best first by GWS epsilon or by stiffness (the smallest eigenvalue of the grasp stiffness K\n"
      "in the metric (f, tau/rho) per (v, rho w), N/m; contacts 1000 N/m, tendon at constant tension; ties by epsilon,\n"
      "then pose order), at most N of them with --top, each comment naming its rank and stiffness; the table names\n"
      "each object's best. The CSV lists every candidate either way (its columns epsilon and stiffness).\n"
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
  app.add_option("--rank-by", o->rank_by, "rank each object's stable candidates in its pool by epsilon or stiffness, best first")
      ->check(CLI::IsMember({"epsilon", "stiffness"}));
  app.add_option("--top", o->top, "keep the N best stable candidates in each pool (ranked by --rank-by, default epsilon)")
      ->check(finite_in(1, 1e6, ""));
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
    if (!o->rank_by.empty()) command += " --rank-by " + o->rank_by;
    if (o->top > 0) command += " --top " + std::to_string(o->top);
    if (!o->output.empty()) command += " -o " + o->output;
    return run_candidates(*o, command);
  };
}

}  // namespace eigenhand::cli
