#include "lib/render/per_grasp_plot.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>

#include "lib/io/csv_fields.hpp"
#include "lib/io/number_format.hpp"
#include "lib/render/svg_canvas.hpp"
#include "lib/render/svg_painter.hpp"

namespace eigenhand::render {
namespace {

// The picture's layout, px: the residual plot above the status strip, the
// strip's legend to their right, the object names along the top.
constexpr double kWidth = 1200, kHeight = 700;
constexpr double kLeft = 90, kRight = 930;          // both plots
constexpr double kTop = 120, kBottom = 540;          // the residual plot
constexpr double kStripTop = 550, kStripBottom = 634;
constexpr const char* kBaselineColour = "#1f77b4";
constexpr const char* kOptimizedColour = "#ff7f0e";
constexpr const char* kStableColour = "#2ca02c";
// The statuses listed first in the strip's legend, in this order; others follow sorted.
const char* const kStatusOrder[] = {"stable", "unbalanced", "slip"};

std::string status_or_none(const std::vector<std::string>& f, int col) {
  return col < 0 || f[static_cast<std::size_t>(col)].empty() ? "(none)" : f[static_cast<std::size_t>(col)];
}

// 1, 2 or 5 times a power of ten, near span / parts.
double nice_step(double span, double parts) {
  const double raw = span / parts, p = std::pow(10.0, std::floor(std::log10(raw)));
  const double m = raw / p;
  return (m < 1.5 ? 1.0 : m < 3.5 ? 2.0 : m < 7.5 ? 5.0 : 10.0) * p;
}

// Text anchored at its end (tick labels) or turned by `degrees` about its start (names, the y label).
std::string text_at(double x, double y, const std::string& text, double size, const std::string& anchor, double degrees = 0.0) {
  const std::string at = "x=\"" + svg_number(x, 2) + "\" y=\"" + svg_number(y, 2) + "\"";
  const std::string turn = degrees != 0.0 ? " transform=\"rotate(" + svg_number(degrees, 1) + " " + svg_number(x, 2) + " " +
                                                svg_number(y, 2) + ")\""
                                          : "";
  return "<text " + at + turn + " font-size=\"" + svg_number(size, 1) + "\"" +
         (anchor == "start" ? "" : " text-anchor=\"" + anchor + "\"") + ">" + xml_escape(text) + "</text>\n";
}

// A five-pointed star of outer radius r about c.
void star(SvgCanvas& c, const Eigen::Vector2d& at, double r, const std::string& fill) {
  Eigen::Vector2d p[10];
  for (int k = 0; k < 10; ++k) {
    const double a = -M_PI / 2 + k * M_PI / 5, rk = k % 2 ? 0.4 * r : r;
    p[k] = at + rk * Eigen::Vector2d(std::cos(a), std::sin(a));
  }
  c.polygon(p, 10, fill);
}

void square(SvgCanvas& c, const Eigen::Vector2d& at, double side, const std::string& fill) {
  c.rect(at - Eigen::Vector2d::Constant(side / 2), side, side, fill, "", 0.0);
}

void polyline(SvgCanvas& c, const std::vector<Eigen::Vector2d>& points, const std::string& colour) {
  if (points.size() < 2) return;
  std::string s = "<polyline points=\"";
  for (std::size_t i = 0; i < points.size(); ++i) s += (i ? " " : "") + c.point(points[i]);
  c.raw(s + "\" fill=\"none\" stroke=\"" + colour + "\" stroke-width=\"1\" stroke-linejoin=\"round\"/>\n", Box2{});
}

// The key of the residual plot, top left inside the frame.
void residual_key(SvgCanvas& c, const std::string& objective, bool stable_baseline, bool stable_optimized) {
  struct Entry {
    std::string label;
    int marker;  // 0 circle + line, 1 square + line, 2 open circle, 3 star
  };
  std::vector<Entry> entries = {{"baseline", 0}, {"optimized (" + objective + ")", 1}};
  if (stable_baseline) entries.push_back({"stable, baseline", 2});
  if (stable_optimized) entries.push_back({"stable, optimized", 3});
  double width = 0;
  for (const auto& e : entries) width = std::max(width, text_width(e.label, 10));
  const double x = kLeft + 8, y = kTop + 8, row = 17;
  c.rect({x, y}, 40 + width + 10, row * static_cast<double>(entries.size()) + 8, "#ffffff", "#cccccc", 0.8);
  for (std::size_t k = 0; k < entries.size(); ++k) {
    const double cy = y + 4 + row * (static_cast<double>(k) + 0.5);
    const Eigen::Vector2d mid(x + 20, cy);
    switch (entries[k].marker) {
      case 0: c.line({x + 6, cy}, {x + 34, cy}, kBaselineColour, 1.0), c.circle(mid, 2.5, kBaselineColour); break;
      case 1: c.line({x + 6, cy}, {x + 34, cy}, kOptimizedColour, 1.0), square(c, mid, 5, kOptimizedColour); break;
      case 2: c.circle(mid, 5.5, "none", kBaselineColour, 1.0); break;
      default: star(c, mid, 7, kStableColour); break;
    }
    c.text({x + 40, cy + 3.5}, entries[k].label, 10);
  }
}

}  // namespace

PerGraspTable read_per_grasp_csv(const std::string& csv) {
  std::istringstream in(csv);
  std::string line;
  if (!std::getline(in, line)) throw std::invalid_argument("per_grasp.csv: empty");
  const std::vector<std::string> header = io::csv_split(line);
  const auto column = [&](const std::string& name, bool required) {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end() && required) throw std::invalid_argument("per_grasp.csv:1: no column '" + name + "'");
    return it == header.end() ? -1 : static_cast<int>(it - header.begin());
  };
  const int id = column("id", true), object = column("object", true), used = column("used", true);
  const int optimized = column("optimized_residual", true), baseline = column("baseline_residual", true);
  const int free_b = column("baseline_status_free", true), free_o = column("optimized_status_free", true);
  const int fixed_b = column("baseline_status_fixed", false), fixed_o = column("optimized_status_fixed", false);
  std::vector<std::vector<std::string>> rows;
  for (int n = 2; std::getline(in, line); ++n) {
    if (line.empty()) continue;
    std::vector<std::string> f = io::csv_split(line);  // (a quoted note, the last column, may split further)
    if (f.size() < header.size()) throw std::invalid_argument("per_grasp.csv:" + std::to_string(n) + ": fewer fields than the header");
    rows.push_back(std::move(f));
  }
  PerGraspTable t;
  t.total = static_cast<int>(rows.size());
  // The ranking columns: at the actuator force if any grasp was judged so.
  bool fixed = false;
  for (const auto& r : rows) fixed |= fixed_b >= 0 && !r[static_cast<std::size_t>(fixed_b)].empty();
  const int cb = fixed ? fixed_b : free_b, co = fixed ? fixed_o : free_o;
  t.mode = fixed ? "at the actuator force" : "tension free";
  std::vector<std::string> objects;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& r = rows[i];
    t.held_baseline += status_or_none(r, cb) == "stable";
    t.held_optimized += status_or_none(r, co) == "stable";
    if (r[static_cast<std::size_t>(used)] != "yes") continue;
    PerGraspRow row{r[static_cast<std::size_t>(id)], r[static_cast<std::size_t>(object)], 0.0, 0.0, status_or_none(r, cb), status_or_none(r, co)};
    for (const auto& [col, v] : {std::pair<int, double*>{baseline, &row.baseline}, {optimized, &row.optimized}})
      if (!io::csv_number(r[static_cast<std::size_t>(col)], v))
        throw std::invalid_argument("per_grasp.csv:" + std::to_string(i + 2) + ": " + header[static_cast<std::size_t>(col)] + ": '" +
                                    r[static_cast<std::size_t>(col)] + "' is not a number");
    if (std::find(objects.begin(), objects.end(), row.object) == objects.end()) objects.push_back(row.object);
    t.used.push_back(std::move(row));
  }
  const auto rank = [&](const PerGraspRow& r) { return std::find(objects.begin(), objects.end(), r.object) - objects.begin(); };
  std::stable_sort(t.used.begin(), t.used.end(), [&](const PerGraspRow& a, const PerGraspRow& b) {
    return rank(a) != rank(b) ? rank(a) < rank(b) : a.baseline < b.baseline;
  });
  return t;
}

std::string per_grasp_svg(const PerGraspTable& t, const std::string& design, const std::string& objective) {
  const std::size_t n = t.used.size();
  // The plotted ranges: x over [-1, n], y over the residuals with 5% margins.
  const double xmin = -1.0, xmax = std::max(static_cast<double>(n), 1.0);
  double lo = 0.0, hi = 1.0;
  if (n) {
    lo = hi = t.used[0].baseline;
    for (const auto& r : t.used) lo = std::min({lo, r.baseline, r.optimized}), hi = std::max({hi, r.baseline, r.optimized});
  }
  const double pad = hi > lo ? 0.05 * (hi - lo) : std::max(0.05 * std::abs(hi), 1e-9);
  const double ymin = lo - pad, ymax = hi + pad;
  const auto X = [&](double i) { return kLeft + (i - xmin) / (xmax - xmin) * (kRight - kLeft); };
  const auto Y = [&](double v) { return kTop + (ymax - v) / (ymax - ymin) * (kBottom - kTop); };

  SvgCanvas c(2);
  c.text({(kLeft + kRight) / 2, 28}, design + ": stable grasps " + t.mode + ": baseline " + std::to_string(t.held_baseline) +
                                         ", optimized " + std::to_string(t.held_optimized) + " of " + std::to_string(t.total),
         15, "black", true);
  // Grid and ticks: y on the residual plot, x (grasp index) under the strip.
  const double ystep = nice_step(ymax - ymin, 5), xstep = nice_step(xmax - xmin, 7);
  const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(ystep) + 1e-9)));
  std::string ticks;
  for (double k = std::ceil(ymin / ystep); k * ystep <= ymax; k += 1) {
    const double y = Y(k * ystep);
    c.line({kLeft, y}, {kRight, y}, "#b0b0b0", 0.8, 0.3);
    c.line({kLeft - 4, y}, {kLeft, y}, "black", 0.8);
    ticks += text_at(kLeft - 7, y + 3.5, svg_number(k * ystep, decimals), 10, "end");
  }
  for (double k = std::ceil(0.0 / xstep); k * xstep <= xmax; k += 1) {
    const double x = X(k * xstep);
    c.line({x, kTop}, {x, kBottom}, "#b0b0b0", 0.8, 0.3);
    c.line({x, kStripBottom}, {x, kStripBottom + 4}, "black", 0.8);
    ticks += text_at(x, kStripBottom + 17, svg_number(k * xstep, 0), 10, "middle");
  }
  c.raw(ticks, Box2{});
  // Object groups: separators and names along the top.
  std::string names;
  for (std::size_t start = 0; start < n;) {
    std::size_t end = start;
    while (end < n && t.used[end].object == t.used[start].object) ++end;
    if (start) {
      c.line({X(start - 0.5), kTop}, {X(start - 0.5), kBottom}, "#9a9a9a", 0.8);
      c.line({X(start - 0.5), kStripTop}, {X(start - 0.5), kStripBottom}, "black", 1.0);
    }
    names += text_at(X(start + (static_cast<double>(end - start) - 1) / 2.0), kTop - 5, t.used[start].object, 9, "start", -45);
    start = end;
  }
  c.raw(names, Box2{});
  // The residuals: lines, a marker per grasp, the stable ones marked again.
  std::vector<Eigen::Vector2d> base, opt;
  for (std::size_t i = 0; i < n; ++i) {
    base.emplace_back(X(static_cast<double>(i)), Y(t.used[i].baseline));
    opt.emplace_back(X(static_cast<double>(i)), Y(t.used[i].optimized));
  }
  polyline(c, base, kBaselineColour);
  polyline(c, opt, kOptimizedColour);
  c.raw("<g id=\"residual-baseline\">\n", Box2{});
  for (const auto& p : base) c.circle(p, 2.5, kBaselineColour);
  c.raw("</g>\n<g id=\"residual-optimized\">\n", Box2{});
  for (const auto& p : opt) square(c, p, 5, kOptimizedColour);
  c.raw("</g>\n<g id=\"stable-baseline\">\n", Box2{});
  bool any_base = false, any_opt = false;
  for (std::size_t i = 0; i < n; ++i)
    if (t.used[i].baseline_status == "stable") c.circle(base[i], 5.5, "none", kBaselineColour, 1.0), any_base = true;
  c.raw("</g>\n<g id=\"stable-optimized\">\n", Box2{});
  for (std::size_t i = 0; i < n; ++i)
    if (t.used[i].optimized_status == "stable") star(c, opt[i], 7, kStableColour), any_opt = true;
  c.raw("</g>\n", Box2{});
  c.raw("<rect id=\"residual-frame\" x=\"" + svg_number(kLeft, 2) + "\" y=\"" + svg_number(kTop, 2) + "\" width=\"" +
            svg_number(kRight - kLeft, 2) + "\" height=\"" + svg_number(kBottom - kTop, 2) + "\" data-xmin=\"" +
            io::format_shortest(xmin) + "\" data-xmax=\"" + io::format_shortest(xmax) + "\" data-ymin=\"" + io::format_shortest(ymin) +
            "\" data-ymax=\"" + io::format_shortest(ymax) + "\" fill=\"none\" stroke=\"black\" stroke-width=\"0.8\"/>\n",
        Box2{});
  residual_key(c, objective, any_base, any_opt);
  c.raw(text_at(24, (kTop + kBottom) / 2, "unbalanced joint torque [N m]", 12, "middle", -90), Box2{});

  // The status strip: a row of cells per design.
  const double row_h = (kStripBottom - kStripTop) / 2;
  const char* designs[2] = {"baseline", "optimized"};
  std::vector<std::string> seen;
  for (int k = 0; k < 2; ++k) {
    c.raw(std::string("<g id=\"status-") + designs[k] + "\">\n", Box2{});
    for (std::size_t i = 0; i < n; ++i) {
      const std::string& st = k ? t.used[i].optimized_status : t.used[i].baseline_status;
      if (std::find(seen.begin(), seen.end(), st) == seen.end()) seen.push_back(st);
      c.rect({X(i - 0.5), kStripTop + row_h * (k + 0.08)}, X(1.0) - X(0.0), 0.84 * row_h, status_colour(st), "#ffffff", 0.3);
    }
    c.raw("</g>\n" + text_at(kLeft - 7, kStripTop + row_h * (k + 0.5) + 3.5, designs[k], 10, "end"), Box2{});
  }
  c.rect({kLeft, kStripTop}, kRight - kLeft, kStripBottom - kStripTop, "none", "black", 0.8);
  c.text({(kLeft + kRight) / 2, kStripBottom + 42}, "grasp (grouped by object, sorted by baseline residual)", 12, "black", true);
  // Its legend: every status seen, the known ones first, with its count per design.
  std::vector<std::string> order, others;
  for (const char* name : kStatusOrder)
    if (std::find(seen.begin(), seen.end(), name) != seen.end()) order.push_back(name);
  for (const auto& st : seen)
    if (std::find(std::begin(kStatusOrder), std::end(kStatusOrder), st) == std::end(kStatusOrder)) others.push_back(st);
  std::sort(others.begin(), others.end());
  order.insert(order.end(), others.begin(), others.end());
  const double lx = kRight + 12;
  c.text({lx, kStripTop + 10}, "status (" + t.mode + ")", 10);
  for (std::size_t k = 0; k < order.size(); ++k) {
    int nb = 0, no = 0;
    for (const auto& r : t.used) nb += r.baseline_status == order[k], no += r.optimized_status == order[k];
    const double y = kStripTop + 26 + 16 * static_cast<double>(k);
    c.rect({lx, y - 9}, 10, 10, status_colour(order[k]), "", 0.0);
    c.text({lx + 16, y}, order[k] + ": baseline " + std::to_string(nb) + ", optimized " + std::to_string(no), 10);
  }
  return svg_document(kWidth, kHeight, c.body(), design + ": unbalanced joint torque per grasp, baseline and optimized (" + objective + ")");
}

}  // namespace eigenhand::render
