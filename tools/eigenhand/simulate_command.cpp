// eigenhand simulate: one grasp execution (thesis Algorithm 2) of a design on an
// object, from a given object pose or from one of the candidate starts; can
// dump the posture along the tension ramp and the contact events for plotting.
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "lib/model/link_shapes.hpp"
#include "lib/io/output_plan.hpp"
#include "lib/model/design_loader.hpp"
#include "lib/io/json_numbers.hpp"
#include "tools/eigenhand/cli_common.hpp"
#include "tools/eigenhand/option_checks.hpp"
#include "tools/eigenhand/json_number.hpp"
#include "tools/eigenhand/closing_options.hpp"
#include "tools/eigenhand/commands.hpp"

namespace eigenhand::cli {
namespace {

struct SimulateOptions {
  ClosingOptions common;
  std::string object = data_path("pools/objects/cylinder.obj");
  std::vector<double> position, rpy;
  int candidate = -1, count = 400;
  std::string json, trace;
  bool quiet = false;
};

// JSON numbers: non-finite values become null.

int run_simulate(const SimulateOptions& o) {
  const model::HandModel m = load_hand(o.common.design, parse_overrides(o.common.set), o.common.package_path);
  io::OutputPlan plan("simulate");
  plan_design_inputs(plan, o.common.design, m);
  plan.input("--object", o.object);
  plan.file("--json", o.json);
  plan.file("--trace", o.trace);
  const std::vector<double> values = m.parameter_values();
  const sim::HandGeometry hand = sim::make_hand_geometry(m, model::load_link_meshes(m));
  const geometry::CollisionMesh object(load_object(o.object, o.common.allow_open_mesh, o.common.units.metres()));
  sim::CandidateSettings s;
  s.count = std::max(o.count, o.candidate + 1);
  s.closing = o.common.closing;
  s.closing.trace = !o.trace.empty();
  std::string why;
  if (!s.IsValid(&why)) throw std::invalid_argument(why);
  if (o.candidate >= 0 && !o.position.empty()) throw std::invalid_argument("give --candidate or --position, not both");

  sim::CandidateResult r;
  if (o.candidate >= 0) {
    if (o.candidate >= o.count) throw std::invalid_argument("--candidate must be < -n");
    const sim::HandAxes axes = sim::infer_hand_axes(m, values, hand, s);
    const auto starts = sim::candidate_poses(object.mesh(), axes, s);
    r = sim::run_candidate(m, values, hand, object, axes, starts[static_cast<std::size_t>(o.candidate)], s);
  } else {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    if (!o.position.empty()) T.translation() << o.position[0], o.position[1], o.position[2];
    if (!o.rpy.empty())
      T.linear() = (Eigen::AngleAxisd(o.rpy[2], Eigen::Vector3d::UnitZ()) *
                    Eigen::AngleAxisd(o.rpy[1], Eigen::Vector3d::UnitY()) *
                    Eigen::AngleAxisd(o.rpy[0], Eigen::Vector3d::UnitX()))
                       .toRotationMatrix();
    const geometry::Mesh& om = object.mesh();
    r.object_pose = T;
    r.object_origin = T * (0.5 * (om.vertices.colwise().minCoeff() + om.vertices.colwise().maxCoeff()).transpose());
    r.closing = sim::simulate_closing(m, values, hand, object, T, r.object_origin, s.closing);
  }
  const sim::ClosingResult& c = r.closing;

  // Render, then write.
  std::string json_text, trace_text;
  if (!o.json.empty()) {
    nlohmann::ordered_json j;
    j["design"] = m.name;
    j["object"] = o.object;
    j["outcome"] = r.miss ? "miss" : to_string(c.status);
    j["message"] = c.message;
    j["object_pose"] = pose_json(r.object_pose);
    j["max_unbalance"] = cli::json_number(c.max_unbalance);
    j["final_unbalance"] = cli::json_number(c.final_unbalance);
    j["epsilon"] = cli::json_number(c.epsilon);
    j["actuation"] = c.actuation;
    j["min_distance"] = cli::json_number(c.min_distance);
    nlohmann::ordered_json q;
    for (int i = 0; i < m.dofs() && i < c.q.size(); ++i)
      q[m.joints[static_cast<std::size_t>(m.dof_joints[static_cast<std::size_t>(i)])].name] = c.q[i];
    j["joints"] = q;
    // The joints resting on a limit at the end, as a pool's `stops` names them.
    nlohmann::ordered_json stops = nlohmann::ordered_json::object();
    for (const auto& [dof, side] : c.stops)
      stops[m.joints[static_cast<std::size_t>(m.dof_joints[static_cast<std::size_t>(dof)])].name] = side > 0 ? "upper" : "lower";
    j["stops"] = stops;
    j["contacts"] = nlohmann::json::array();
    for (std::size_t k = 0; k < c.contacts.size(); ++k) {
      const auto& ct = c.contacts[k];
      nlohmann::ordered_json e;
      e["link"] = m.links[static_cast<std::size_t>(ct.link)].name;
      e["position"] = {ct.position.x(), ct.position.y(), ct.position.z()};
      e["normal"] = {ct.normal.x(), ct.normal.y(), ct.normal.z()};
      if (c.final_qp.normal_forces.size() == static_cast<Eigen::Index>(c.contacts.size()))
        e["normal_force"] = cli::json_number(c.final_qp.normal_forces[static_cast<Eigen::Index>(k)]);
      j["contacts"].push_back(e);
    }
    j["events"] = nlohmann::json::array();
    for (const auto& ev : c.events)
      j["events"].push_back({{"actuation", ev.actuation},
                             {"link", m.links[static_cast<std::size_t>(ev.link)].name},
                             {"point", {ev.point.x(), ev.point.y(), ev.point.z()}},
                             {"normal", {ev.normal.x(), ev.normal.y(), ev.normal.z()}},
                             {"qp", analysis::to_string(ev.qp)},
                             {"unbalance", cli::json_number(ev.unbalance)}});
    json_text = io::shortest_json_numbers(j.dump(2)) + "\n";
  }
  if (!o.trace.empty()) {
    std::ostringstream t;
    t << "step,actuation,tension,contacts";
    for (int i = 0; i < m.dofs(); ++i)
      t << "," << m.joints[static_cast<std::size_t>(m.dof_joints[static_cast<std::size_t>(i)])].name;
    t << "\n";
    const double force = m.actuators.empty() ? 0.0 : m.actuators[0].force;
    for (std::size_t k = 0; k < c.trace.size(); ++k) {
      t << k << "," << num(c.trace[k].actuation) << "," << num(c.trace[k].actuation * force) << ","
        << c.trace[k].contacts;
      for (int i = 0; i < c.trace[k].q.size(); ++i) t << "," << num(c.trace[k].q[i]);
      t << "\n";
    }
    trace_text = t.str();
  }
  if (!o.json.empty()) plan.put(o.json, json_text);
  if (!o.trace.empty()) plan.put(o.trace, trace_text);
  plan.publish();
  if (!o.quiet) {
    std::cout << "design " << m.name << ", object " << o.object << "\n";
    std::cout << "outcome " << (r.miss ? "miss" : to_string(c.status))
              << (c.message.empty() ? "" : " (" + c.message + ")") << "\n";
    if (!r.miss) {
      std::cout << "contacts " << c.contacts.size() << ", actuation reached " << num(c.actuation) << ", max unbalance "
                << num(c.max_unbalance) << " N, final unbalance " << num(c.final_unbalance) << " N, epsilon "
                << num(c.epsilon) << "\n";
      for (const auto& ev : c.events)
        std::cout << "  contact at s = " << num(ev.actuation) << " on "
                  << m.links[static_cast<std::size_t>(ev.link)].name << ": QP " << analysis::to_string(ev.qp)
                  << ", unbalance " << num(ev.unbalance) << " N\n";
      std::cout << "steps " << c.steps << ", distance queries " << c.distance_queries << ", " << c.seconds * 1e3
                << " ms\n";
    }
  }
  return kOk;
}

}  // namespace

Runner add_simulate_command(CLI::App& app) {
  auto o = std::make_shared<SimulateOptions>();
  app.description(
      "One grasp execution (thesis Algorithm 2): the actuation rises from zero to the design's force; free joints\n"
      "follow the tendon-spring equilibrium, a link that touches the object stops with every joint up to the palm,\n"
      "the others keep closing; the per-grasp QP is solved at every contact event and at full force.\n"
      "Start from an object pose in the hand's base frame (--position, --rpy) or from a candidate start\n"
      "(--candidate K of -n N, as `eigenhand candidates` numbers them). --trace writes the posture along the\n"
      "ramp as CSV, --json the outcome, contacts and events. Defaults: designs/sdm4f, pools/objects/cylinder.obj.");
  add_closing_flags(app, o->common);
  app.add_option("--object", o->object, "object mesh (metres)")->capture_default_str();
  app.add_option("--position", o->position, "object position in the hand's base frame, x y z (m)")->check(finite_in(-10, 10, "m"))->expected(3);
  app.add_option("--rpy", o->rpy, "object orientation, roll pitch yaw (rad, about fixed x, y, z)")->check(finite_in(-10, 10, "rad"))->expected(3);
  app.add_option("--candidate", o->candidate, "run candidate K (0-based) of the -n candidate starts")->check(finite_in(0, 99999, ""));
  app.add_option("-n,--count", o->count, "number of candidate starts --candidate refers to")->check(finite_in(1, 100000, ""))->capture_default_str();
  app.add_option("--json", o->json, "write the outcome as JSON to FILE");
  app.add_option("--trace", o->trace, "write the posture along the ramp as CSV to FILE");
  app.add_flag("--quiet,-q", o->quiet, "no summary");
  return [o] { return run_simulate(*o); };
}

}  // namespace eigenhand::cli
