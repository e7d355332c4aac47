#include "lib/validate/validation_report.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <mujoco/mujoco.h>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "lib/io/json_numbers.hpp"
#include "lib/validate/weight_loads.hpp"
#include "lib/io/number_format.hpp"
#include "lib/io/pose_text.hpp"
#include "lib/sim/closing.hpp"

namespace eigenhand::validate {

const char* axis_label(const Eigen::Vector3d& d) {
  for (int k = 0; k < 6; ++k)
    if ((d - gravity_direction(k)).norm() < 1e-12) return gravity_direction_label(k);
  return "?";
}

namespace {

std::string num(double v) { return io::format_round_trip(v); }

using Row = TableRow;

constexpr int kLift = kLiftDirection;

// The quasistatic analysis with the object's weight (weight_loads.hpp,
// set_weight_loads): which directions a stable grasp balances, the leftover
// wrench over the weight in each (0 when balanced, +inf when the closing gave
// no loaded QP), and the margin: the largest factor it still balances (0: not
// even the weight).
struct LoadedVerdict {
  std::array<bool, 6> held{};
  std::array<double, 6> unbalance{};
  std::array<double, 6> margin{};
  int count = 0;
  double margins = 0;  // sum over the directions
  double lift_capacity = 0;  // the largest multiple of the weight balanced along +z (ClosingSettings::capacity_loads)
};
LoadedVerdict loaded_verdict(const sim::ClosingResult& c, double weight) {
  LoadedVerdict l;
  l.unbalance.fill(std::numeric_limits<double>::infinity());
  if (!sim::is_stable(c.status) || c.load_qp.size() != 6 * kLoadFactors.size()) return l;
  for (std::size_t f = 0; f < kLoadFactors.size(); ++f)
    for (std::size_t k = 0; k < 6; ++k) {
      const analysis::EquilibriumResult& e = c.load_qp[6 * f + k];
      const bool ok = e.status == analysis::GraspStatus::stable;
      if (ok) l.margin[k] = std::max(l.margin[k], kLoadFactors[f]);
      if (f > 0) continue;
      l.held[k] = ok;
      l.unbalance[k] = ok ? 0.0 : (std::isfinite(e.unbalanced) ? e.unbalanced / weight : l.unbalance[k]);
      l.count += ok;
    }
  for (double m : l.margin) l.margins += m;
  if (c.load_capacity.size() == 1) l.lift_capacity = c.load_capacity[0].multiple;
  return l;
}

// Held when gravity pulls the object out of the palm, toward the fingertips
// (+z of the hand's frame, its approach direction): the hand lifting the
// object from above, the thesis' "held in the hand against gravity".
bool held_lift(const RolloutResult& r) {
  for (const auto& d : r.directions)
    if (d.direction.z() > 0.5) return d.held;
  return false;
}


bool balanced(sim::ClosingStatus s) { return s == sim::ClosingStatus::stable || s == sim::ClosingStatus::low_epsilon; }

// Ordered by the analysis (thesis §6.3.2): stable first; then by the final
// unbalanced wrench (balanced grasps count as 0); then by epsilon, larger first.
bool better(const Row& a, const Row& b) {
  const auto& x = a.q.closing;
  const auto& y = b.q.closing;
  const bool sx = sim::is_stable(x.status), sy = sim::is_stable(y.status);
  if (sx != sy) return sx;
  auto unb = [](const sim::ClosingResult& c) {
    if (balanced(c.status)) return 0.0;
    return std::isfinite(c.final_unbalance) ? c.final_unbalance : std::numeric_limits<double>::infinity();
  };
  if (unb(x) != unb(y)) return unb(x) < unb(y);
  const double ex = std::isfinite(x.epsilon) ? x.epsilon : -1.0, ey = std::isfinite(y.epsilon) ? y.epsilon : -1.0;
  if (ex != ey) return ex > ey;
  return a.q.start.index < b.q.start.index;
}

// The order of #GA: by the analysis as above, or with --rank-by stiffness
// the stable ones by their stiffness first (sim::ranks_before: larger first,
// then epsilon, then pose order).
bool ranked_before(const Row& a, const Row& b, sim::RankBy by) {
  const bool sa = sim::is_stable(a.q.closing.status), sb = sim::is_stable(b.q.closing.status);
  if (by == sim::RankBy::stiffness && sa && sb)
    return sim::ranks_before(by, a.q.closing.epsilon, a.stiffness, a.q.start.index, b.q.closing.epsilon, b.stiffness,
                             b.q.start.index);
  return better(a, b);
}

// The median of the finite values (NaN when there are none).
double median(std::vector<double> v) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// #GA of one object chosen by one measure: how many, how many held in
// MuJoCo, and the medians of both measures among them.
struct Ranked {
  int n = 0, held_six = 0, held_lift = 0;
  double epsilon = 0, stiffness = 0;  // medians
};
Ranked ranked_top(std::vector<const Row*> g, sim::RankBy by, int top) {
  std::sort(g.begin(), g.end(), [by](const Row* a, const Row* b) { return ranked_before(*a, *b, by); });
  Ranked r;
  std::vector<double> eps, stiff;
  for (const Row* row : g) {
    if (r.n >= top || !sim::is_stable(row->q.closing.status)) break;
    ++r.n;
    r.held_six += row->r.held;
    r.held_lift += held_lift(row->r);
    eps.push_back(row->q.closing.epsilon);
    stiff.push_back(row->stiffness);
  }
  r.epsilon = median(eps);
  r.stiffness = median(stiff);
  return r;
}

}  // namespace

namespace {

// The thesis' Table 6.1 (its dynamic test; #GA is the number of best candidates it tested):
// #G, %G, #GA, %GA, time.
const std::map<std::string, std::vector<double>>& thesis_table() {
  static const std::map<std::string, std::vector<double>> thesis = {{"flask", {542, 13, 8, 100, 45.18}},
                                                                    {"airplane", {849, 9, 10, 90, 75.14}},
                                                                    {"mug", {337, 14, 10, 90, 29.56}},
                                                                    {"phone", {177, 44, 10, 100, 16.17}},
                                                                    {"glass", {220, 39, 10, 80, 36.9}}};
  return thesis;
}

// Quasistatic outcome -> MuJoCo held six, not, held lift, not.
using Confusion = std::map<std::string, std::array<int, 4>>;

// What the table's sections share while they are written.
struct Report {
  Report(ValidationTable& table, const TableReportOptions& options) : rows(table.rows), o(options) {
    for (const TableObjectResult& r : table.objects) {
      names.push_back(r.name);
      weights[r.name] = r.weight;
      pieces[r.name] = r.pieces;
      ap_time[r.name] = r.approach_seconds;
      qs_time[r.name] = r.quasistatic_seconds;
      mj_time[r.name] = r.mujoco_seconds;
    }
  }
  std::vector<Row>& rows;
  const TableReportOptions& o;
  std::vector<std::string> names;
  std::map<std::string, double> weights, ap_time, qs_time, mj_time;  // N, s
  std::map<std::string, int> pieces;
  std::ostringstream t;
  char line[400];
  nlohmann::ordered_json per_object;  // the table's numbers, for --json
  nlohmann::ordered_json lift_by_margin = nlohmann::ordered_json::array();
  nlohmann::ordered_json ranking;  // per object: #GA by epsilon and by stiffness, for --json
  // Sums over the objects of the analysis rows, for their mean.
  double sum_g = 0, sum_ga = 0, sum_gl = 0, sum_gal = 0, sum_ams = 0, sum_qms = 0, sum_mms = 0;
  int objects_with_ga = 0;

  void header();
  void analysis_row(const std::string& name, Confusion& confusion);
  void analysis_mean();
  void confusion_table(const Confusion& confusion);
  void summary(const char* what, const char* which, int a, int b, int c, int d);
  void ranking_section();
  void loaded_section();
  void loaded_row(const std::string& name, std::array<int, 4>& c6, std::array<int, 4>& cl, double& sum_l6, double& sum_ll,
                  int& with_l6, int& with_ll);
  void lift_by_margin_line();
  std::string csv() const;
  std::string json() const;
};

void Report::header() {
  const int v = mj_version();
  t << "design " << o.design << ", " << o.count << " candidates per object, MuJoCo " << v / 100 << "." << v / 10 % 10 << "."
    << v % 10 << ", object density " << num(o.density) << " kg/m^3\n";
  t << "held: after closing and release the object stays within " << num(1e3 * o.rollout.position_tolerance) << " mm and "
    << num(o.rollout.angle_tolerance) << " rad and comes to rest (drift < " << num(1e3 * o.rollout.max_drift_velocity)
    << " mm/s) under gravity, " << num(o.rollout.hold_time) << " s;\n"
    << "  all six: along each of +-x, +-y, +-z of the hand's frame in turn; lift: along +z (out of the palm).\n";
  t << "#G: candidates that touched the object; %G: held in MuJoCo among them; #GA: best by quasistatic analysis\n"
    << (o.rank_by == sim::RankBy::stiffness ? "(stable ones, ordered by stiffness then epsilon, at most "
                                            : "(stable ones, ordered by final unbalance then epsilon, at most ")
    << o.top << "); %GA: held among them. Times: per touched candidate, mean, one thread's wall time: the\n"
       "approach (where both methods start), the quasistatic closing and analysis from there, the MuJoCo rollout\n"
       "from there; ratio: MuJoCo over analysis.\n";
  t << "                      ---- all six ----   --- lift (+z) ---                           ------------ ms ------------\n";
  t << "object     #G  stable  %G   #GA  %GA      %G   #GA  %GA   | thesis #G  %G #GA  %GA | approach analysis  MuJoCo ratio\n";
}

// One object's row of the analysis table; marks its top rows.
void Report::analysis_row(const std::string& name, Confusion& confusion) {
  const auto& thesis = thesis_table();
  std::vector<Row*> g;
  for (auto& r : rows)
    if (r.object == name && r.touched) g.push_back(&r);
  int held = 0, lift = 0, stable = 0;
  double ap_sum = 0, qs_sum = 0, mj_sum = 0;
  for (Row* r : g) {
    ap_sum += r->approach_seconds;
    held += r->r.held;
    lift += held_lift(r->r);
    stable += sim::is_stable(r->q.closing.status);
    qs_sum += r->q.seconds;
    mj_sum += r->r.seconds;
    auto& c = confusion[sim::to_string(r->q.closing.status)];
    ++c[r->r.held ? 0 : 1];
    ++c[held_lift(r->r) ? 2 : 3];
  }
  std::sort(g.begin(), g.end(), [this](const Row* a, const Row* b) { return ranked_before(*a, *b, o.rank_by); });
  int ga = 0, ga_held = 0, ga_lift = 0;
  for (Row* r : g) {
    if (ga >= o.top || !sim::is_stable(r->q.closing.status)) break;
    r->top = true;
    ++ga;
    ga_held += r->r.held;
    ga_lift += held_lift(r->r);
  }
  auto pct = [](int a, std::size_t b) { return b ? 100.0 * a / static_cast<double>(b) : 0.0; };
  const double pg = pct(held, g.size()), pga = pct(ga_held, static_cast<std::size_t>(ga));
  const double pgl = pct(lift, g.size()), pgal = pct(ga_lift, static_cast<std::size_t>(ga));
  sum_g += pg, sum_gl += pgl;
  if (ga) sum_ga += pga, sum_gal += pgal, ++objects_with_ga;
  const auto sd = thesis.count(name) ? thesis.at(name) : std::vector<double>{0, 0, 0, 0, 0};
  const double ams = g.empty() ? 0 : 1e3 * ap_sum / g.size(), qms = g.empty() ? 0 : 1e3 * qs_sum / g.size(),
               mms = g.empty() ? 0 : 1e3 * mj_sum / g.size();
  sum_ams += ap_sum, sum_qms += qs_sum, sum_mms += mj_sum;
  nlohmann::ordered_json& jo = per_object[name];
  jo["touched"] = g.size();
  jo["stable"] = stable;
  jo["held_six"] = held;
  jo["held_lift"] = lift;
  jo["top"] = ga;
  jo["top_held_six"] = ga_held;
  jo["top_held_lift"] = ga_lift;
  if (o.timings) {
    jo["approach_ms_per_candidate"] = ams;
    jo["quasistatic_ms_per_candidate"] = qms;
    jo["mujoco_ms_per_candidate"] = mms;
  }
  std::snprintf(line, sizeof line,
                "%-9s %4zu %5d %5.1f%% %4d %4.0f%%   %5.1f%% %4d %4.0f%%   | %7.0f %3.0f%% %3.0f %4.0f%% | %8.2f %8.2f %7.1f %4.0fx\n",
                name.c_str(), g.size(), stable, pg, ga, pga, pgl, ga, pgal, sd[0], sd[1], sd[2], sd[3], ams, qms, mms,
                qms > 0 ? mms / qms : 0.0);
  t << line;
}

void Report::analysis_mean() {
  std::size_t all_g = 0;
  for (const Row& r : rows) all_g += r.touched;
  const double n_obj = names.empty() ? 1.0 : static_cast<double>(names.size());
  std::snprintf(line, sizeof line,
                "mean                 %5.1f%%      %4.0f%%   %5.1f%%      %4.0f%%   | thesis:  24%%      92%%  | %8.2f %8.2f %7.1f %4.0fx\n",
                sum_g / n_obj, objects_with_ga ? sum_ga / objects_with_ga : 0.0, sum_gl / n_obj,
                objects_with_ga ? sum_gal / objects_with_ga : 0.0, all_g ? 1e3 * sum_ams / all_g : 0.0,
                all_g ? 1e3 * sum_qms / all_g : 0.0, all_g ? 1e3 * sum_mms / all_g : 0.0,
                sum_qms > 0 ? sum_mms / sum_qms : 0.0);
  t << line;
  std::snprintf(line, sizeof line, "counting the approach in the quasistatic time as well: %.0fx\n",
                sum_ams + sum_qms > 0 ? sum_mms / (sum_ams + sum_qms) : 0.0);
  t << line;
}

void Report::confusion_table(const Confusion& confusion) {
  t << "\nconfusion over all touched candidates (quasistatic outcome against MuJoCo):\n";
  t << "quasistatic          six: held  not held   lift: held  not held\n";
  int tp = 0, fp = 0, fn = 0, tn = 0, ltp = 0, lfp = 0, lfn = 0, ltn = 0;
  for (const auto& [label, c] : confusion) {
    std::snprintf(line, sizeof line, "%-20s %9d %9d %11d %9d\n", label.c_str(), c[0], c[1], c[2], c[3]);
    t << line;
    const bool st = label == "stable";
    (st ? tp : fn) += c[0];
    (st ? fp : tn) += c[1];
    (st ? ltp : lfn) += c[2];
    (st ? lfp : ltn) += c[3];
  }
  summary("six", "stable", tp, fp, fn, tn);
  summary("lift", "stable", ltp, lfp, lfn, ltn);
}

void Report::summary(const char* what, const char* which, int a, int b, int c, int d) {
  std::snprintf(line, sizeof line,
                "%s: of the %s, %d held and %d not (%.0f%%); of the others, %d held and %d not (%.0f%%)\n", what, which,
                a, b, a + b ? 100.0 * a / (a + b) : 0.0, c, d, c + d ? 100.0 * c / (c + d) : 0.0);
  t << line;
}

// #GA by each measure side by side, whichever --rank-by chose: how many of
// each held in MuJoCo, and both measures' medians among them.
void Report::ranking_section() {
  t << "\n#GA by epsilon and by stiffness (the smallest eigenvalue of the grasp stiffness K in the metric (f, tau/rho)\n"
       "per (v, rho w), N/m, about the final QP: contacts 1000 N/m, tendon at constant tension; medians over the #GA):\n";
  t << "           -------------- by epsilon ---------------     ------------- by stiffness --------------\n";
  t << "object     #GA  %GA six %GA lift  epsilon  stiffness     #GA  %GA six %GA lift  epsilon  stiffness\n";
  for (const std::string& name : names) {
    std::vector<const Row*> g;
    for (const Row& r : rows)
      if (r.object == name && r.touched) g.push_back(&r);
    const Ranked e = ranked_top(g, sim::RankBy::epsilon, o.top), k = ranked_top(g, sim::RankBy::stiffness, o.top);
    auto pct = [](int a, int b) { return b ? 100.0 * a / b : 0.0; };
    std::snprintf(line, sizeof line, "%-9s %4d %7.0f%% %7.0f%% %8.4g %10.4g   %5d %7.0f%% %7.0f%% %8.4g %10.4g\n",
                  name.c_str(), e.n, pct(e.held_six, e.n), pct(e.held_lift, e.n), e.epsilon, e.stiffness, k.n,
                  pct(k.held_six, k.n), pct(k.held_lift, k.n), k.epsilon, k.stiffness);
    t << line;
    auto jr = [](const Ranked& r) {
      nlohmann::ordered_json j;
      j["top"] = r.n;
      j["top_held_six"] = r.held_six;
      j["top_held_lift"] = r.held_lift;
      j["median_epsilon"] = std::isfinite(r.epsilon) ? nlohmann::ordered_json(r.epsilon) : nlohmann::ordered_json();
      j["median_stiffness"] = std::isfinite(r.stiffness) ? nlohmann::ordered_json(r.stiffness) : nlohmann::ordered_json();
      return j;
    };
    ranking[name]["epsilon"] = jr(e);
    ranking[name]["stiffness"] = jr(k);
  }
}

// The same with the weight in the analysis: the final QP of every stable
// grasp again with the object's weight along each rollout direction.
void Report::loaded_section() {
  t << "\nwith the weight in the quasistatic analysis (the final QP with the object's weight at its centre of mass\n"
       "along each direction, and twice and four times it; #GA: stable ones, ordered by directions balanced, then\n"
       "by the margins (the largest multiple still balanced, summed), then leftover wrench over the weight, then as\n"
       "above; lift: by the capacity along +z first, the largest multiple of the weight balanced, to 1%, at most\n"
       "1024):\n";
  t << "object    weight N  qs six  qs lift   #GA six  %GA six   #GA lift  %GA lift\n";
  double sum_l6 = 0, sum_ll = 0;
  int with_l6 = 0, with_ll = 0;
  std::array<int, 4> c6{}, cl{};  // label held & MuJoCo held, label & not, no label & held, neither
  for (const std::string& name : names) loaded_row(name, c6, cl, sum_l6, sum_ll, with_l6, with_ll);
  std::snprintf(line, sizeof line, "mean                                         %7.0f%%            %8.0f%%\n",
                with_l6 ? sum_l6 / with_l6 : 0.0, with_ll ? sum_ll / with_ll : 0.0);
  t << line;
  summary("six", "stable grasps balancing the weight in all six", c6[0], c6[1], c6[2], c6[3]);
  summary("lift", "stable grasps balancing it along +z", cl[0], cl[1], cl[2], cl[3]);
}

// One object's row of the loaded table; marks its top rows by the loaded analysis.
void Report::loaded_row(const std::string& name, std::array<int, 4>& c6, std::array<int, 4>& cl, double& sum_l6,
                        double& sum_ll, int& with_l6, int& with_ll) {
  std::vector<std::pair<Row*, LoadedVerdict>> g;
  for (auto& r : rows)
    if (r.object == name && r.touched) g.emplace_back(&r, loaded_verdict(r.q.closing, weights[name]));
  int qs6 = 0, qsl = 0;
  for (const auto& [r, l] : g) {
    const bool six = l.count == 6, lift = l.held[kLift];
    qs6 += six, qsl += lift;
    ++c6[(six ? 0 : 2) + (r->r.held ? 0 : 1)];
    ++cl[(lift ? 0 : 2) + (held_lift(r->r) ? 0 : 1)];
  }
  auto total = [](const LoadedVerdict& l) {
    double x = 0;
    for (double u : l.unbalance) x += u;
    return x;
  };
  auto by_six = [&](const std::pair<Row*, LoadedVerdict>& a, const std::pair<Row*, LoadedVerdict>& b) {
    if (a.second.count != b.second.count) return a.second.count > b.second.count;
    if (a.second.margins != b.second.margins) return a.second.margins > b.second.margins;
    if (total(a.second) != total(b.second)) return total(a.second) < total(b.second);
    return better(*a.first, *b.first);
  };
  auto by_lift = [&](const std::pair<Row*, LoadedVerdict>& a, const std::pair<Row*, LoadedVerdict>& b) {
    if (a.second.lift_capacity != b.second.lift_capacity) return a.second.lift_capacity > b.second.lift_capacity;
    if (a.second.unbalance[kLift] != b.second.unbalance[kLift]) return a.second.unbalance[kLift] < b.second.unbalance[kLift];
    if (a.second.margin[kLift] != b.second.margin[kLift]) return a.second.margin[kLift] > b.second.margin[kLift];
    return by_six(a, b);
  };
  auto pick = [&](auto order, bool Row::*flag, bool lift) {
    std::sort(g.begin(), g.end(), order);
    int n = 0, held = 0;
    for (auto& [r, l] : g) {
      if (n >= o.top || !sim::is_stable(r->q.closing.status)) break;
      r->*flag = true;
      ++n;
      held += lift ? held_lift(r->r) : r->r.held;
    }
    return std::make_pair(n, held);
  };
  const auto [n6, h6] = pick(by_six, &Row::top_loaded_six, false);
  const auto [nl, hl] = pick(by_lift, &Row::top_loaded_lift, true);
  const double p6 = n6 ? 100.0 * h6 / n6 : 0.0, pl = nl ? 100.0 * hl / nl : 0.0;
  if (n6) sum_l6 += p6, ++with_l6;
  if (nl) sum_ll += pl, ++with_ll;
  std::snprintf(line, sizeof line, "%-9s %8.3f %7d %8d %9d %7.0f%% %10d %8.0f%%\n", name.c_str(), weights[name], qs6, qsl,
                n6, p6, nl, pl);
  nlohmann::ordered_json& jl = per_object[name]["loaded"];
  jl["weight"] = weights[name];
  jl["balanced_six"] = qs6;
  jl["balanced_lift"] = qsl;
  jl["top_six"] = n6;
  jl["top_six_held"] = h6;
  jl["top_lift"] = nl;
  jl["top_lift_held"] = hl;
  t << line;
}

void Report::lift_by_margin_line() {
  // The lift in MuJoCo against the margin along +z (the largest multiple of
  // the weight the stable grasp still balances): how much the margin tells.
  std::map<double, std::array<int, 2>> by_margin;  // margin -> lifted, not
  for (const Row& r : rows)
    if (r.touched && sim::is_stable(r.q.closing.status))
      ++by_margin[loaded_verdict(r.q.closing, weights[r.object]).margin[kLift]][held_lift(r.r) ? 0 : 1];
  t << "lift in MuJoCo of the stable grasps by their margin along +z:";
  for (const auto& [margin, c] : by_margin) {
    lift_by_margin.push_back({{"margin", margin}, {"lifted", c[0]}, {"stable", c[0] + c[1]}});
    std::snprintf(line, sizeof line, "  x%g: %d of %d (%.0f%%)", margin, c[0], c[0] + c[1], 100.0 * c[0] / (c[0] + c[1]));
    t << line;
  }
  t << "\n";

}

std::string Report::csv() const {
  std::ostringstream csv;
  csv << "object,index,touched,quasistatic,final_unbalance,epsilon," << (o.timings ? "approach_seconds,quasistatic_seconds," : "") << "top,loaded_directions,"
         "loaded_lift_unbalance,loaded_lift_margin,lift_capacity,top_loaded_six,top_loaded_lift,mujoco,held,"
         "held_lift,directions_held,held_directions,contacts,contact_normal_force,release_displacement,max_displacement,"
         "max_drift_velocity,"
      << (o.timings ? "mujoco_seconds," : "") << "object_pose,stiffness\n";
  for (const Row& r : rows) {
    double maxd = 0, maxv = 0;
    std::string dirs;
    for (const auto& d : r.r.directions)
      if (d.held) dirs += axis_label(d.direction);
    for (const auto& d : r.r.directions) {
      maxd = std::max(maxd, d.max_displacement);
      if (d.held) maxv = std::max(maxv, d.drift_velocity);
    }
    csv << r.object << "," << r.q.start.index << "," << (r.touched ? 1 : 0) << ","
        << (r.q.miss ? "miss" : sim::to_string(r.q.closing.status)) << "," << num(r.q.closing.final_unbalance) << ","
        << num(r.q.closing.epsilon) << "," << (o.timings ? num(r.approach_seconds) + "," + num(r.q.seconds) + "," : "") << (r.top ? 1 : 0) << ",";
    const LoadedVerdict l = loaded_verdict(r.q.closing, weights.at(r.object));
    for (int k = 0; k < 6; ++k)
      if (l.held[static_cast<std::size_t>(k)]) csv << axis_label(gravity_direction(k));
    csv << "," << num(l.unbalance[kLift]) << "," << num(l.margin[kLift]) << "," << num(l.lift_capacity) << ","
        << (r.top_loaded_six ? 1 : 0) << "," << (r.top_loaded_lift ? 1 : 0) << ","
        << (r.touched ? r.r.outcome : "") << "," << (r.touched ? (r.r.held ? "1" : "0") : "") << ","
        << (r.touched ? (held_lift(r.r) ? "1" : "0") : "") << ","
        << (r.touched ? std::to_string(r.r.directions_held) : "") << "," << dirs << "," << (r.touched ? std::to_string(r.r.contacts) : "")
        << "," << (r.touched ? num(r.r.contact_normal_force) : "") << ","
        << (r.touched ? num(r.r.release_displacement) : "") << "," << (r.touched ? num(maxd) : "") << ","
        << (r.touched ? num(maxv) : "") << "," << (o.timings ? (r.touched ? num(r.r.seconds) : "") + "," : "") << "\""
        << io::pose_text(r.q.object_pose) << "\"," << (std::isnan(r.stiffness) ? "" : num(r.stiffness)) << "\n";
  }

  return csv.str();
}

std::string Report::json() const {
  nlohmann::ordered_json j;
  j["design"] = o.design;
  j["candidates_per_object"] = o.count;
  j["density"] = o.density;
  j["top"] = o.top;
  for (const std::string& name : names) {
    j["objects"][name] = per_object.at(name);
    j["objects"][name]["convex_pieces"] = pieces.at(name);
    j["objects"][name]["weight"] = weights.at(name);
    if (o.timings) {
      j["objects"][name]["approach_seconds"] = ap_time.at(name);
      j["objects"][name]["quasistatic_seconds"] = qs_time.at(name);
      j["objects"][name]["mujoco_seconds"] = mj_time.at(name);
    }
    j["objects"][name]["ranking"] = ranking.at(name);
  }
  j["lift_by_margin"] = lift_by_margin;
  j["rank_by"] = sim::to_string(o.rank_by);
  if (o.timings) j["table"] = t.str();  // the text holds the times
  return io::shortest_json_numbers(j.dump(2)) + "\n";
}

}  // namespace

TableReport report_table(ValidationTable& table, const TableReportOptions& o) {
  Report r(table, o);
  r.header();
  Confusion confusion;
  for (const std::string& name : r.names) r.analysis_row(name, confusion);
  r.analysis_mean();
  r.confusion_table(confusion);
  r.ranking_section();
  r.loaded_section();
  r.lift_by_margin_line();
  return {r.t.str(), r.csv(), r.json()};
}

}  // namespace eigenhand::validate
