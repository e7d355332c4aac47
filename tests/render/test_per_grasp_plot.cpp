// The per-grasp picture of `eigenhand optimize` (lib/render/per_grasp_plot):
// six grasps of two objects in optimize's per_grasp.csv columns, with known
// statuses and residuals. Every marker sits where its CSV residual puts it on
// the plot's axes, in the order grouped by object and sorted by baseline
// residual (worked out by hand below), every status cell has its grasp's
// colour, the title counts the stable grasps over every row (used or not),
// the strip's legend counts every status per design, and the columns that
// rank designs are the _fixed ones when any row has one, else the _free ones.
#include <gtest/gtest.h>

#include <regex>
#include <stdexcept>
#include <string>
#include <vector>

#include "lib/render/per_grasp_plot.hpp"
#include "lib/render/svg_painter.hpp"
#include "tests/render/svg_reader.hpp"

using namespace eigenhand;

namespace {

const char* kHeader =
    "id,object,weight,used,optimized_residual,baseline_residual,baseline_status_free,optimized_status_free,"
    "baseline_status_fixed,optimized_status_fixed,note\n";

// Rows out of plotting order: pen before mug in the file is kept (first
// appearance), inside each object the baseline residual sorts. The last row
// is not used (its quoted note holds commas): it counts in the title only.
std::string six_grasps(bool fixed) {
  const auto row = [&](const std::string& id, const std::string& obj, const std::string& opt, const std::string& base,
                       const std::string& bf, const std::string& of, const std::string& bx, const std::string& ox) {
    return id + "," + obj + ",1,yes," + opt + "," + base + "," + bf + "," + of + "," + (fixed ? bx : "") + "," + (fixed ? ox : "") + ",\n";
  };
  return std::string(kHeader) + row("pen-1", "pen", "0.0015", "0.008", "slip", "slip", "slip", "unbalanced") +
         row("mug-1", "mug", "0.001", "0.006", "stable", "stable", "stable", "stable") +
         row("pen-2", "pen", "0.0005", "0.004", "slip", "unbalanced", "slip", "unbalanced") +
         row("mug-2", "mug", "0.0025", "0.002", "stable", "stable", "unbalanced", "stable") +
         row("pen-3", "pen", "0.003", "0.012", "unbalanced", "slip", "slip", "slip") +
         row("mug-3", "mug", "0.002", "0.01", "slip", "stable", "unbalanced", "stable") +
         "glass-1,glass,1,no,,,stable,stable," + (fixed ? "stable,stable" : ",") +
         ",\"not form-closed under its contact model (no x with G x = 0, sum(nu) = F inside the friction cones)\"\n";
}

// The tags of one group of the SVG, by id.
std::vector<std::string> group_tags(const std::string& svg, const std::string& id) {
  const std::size_t start = svg.find("<g id=\"" + id + "\">");
  EXPECT_NE(start, std::string::npos) << id;
  if (start == std::string::npos) return {};
  const std::size_t end = svg.find("</g>", start);
  std::vector<std::string> tags;
  for (std::size_t p = svg.find('<', start + 1); p < end; p = svg.find('<', p + 1)) tags.push_back(svg.substr(p, svg.find('>', p) - p + 1));
  return tags;
}

double attr(const std::string& tag, const std::string& name) { return std::stod(test::svg_attr(tag, name)); }

TEST(PerGraspPlot, MarkersSitOnTheirResidualsInPlottingOrder) {
  const std::string csv = six_grasps(true);
  const render::PerGraspTable t = render::read_per_grasp_csv(csv);
  // By hand: pen (first in the file) sorted by baseline 0.004, 0.008, 0.012; then mug 0.002, 0.006, 0.01.
  const std::vector<std::string> order = {"pen-2", "pen-1", "pen-3", "mug-2", "mug-1", "mug-3"};
  const std::vector<double> base = {0.004, 0.008, 0.012, 0.002, 0.006, 0.01}, opt = {0.0005, 0.0015, 0.003, 0.0025, 0.001, 0.002};
  ASSERT_EQ(t.used.size(), order.size());
  for (std::size_t i = 0; i < order.size(); ++i) EXPECT_EQ(t.used[i].id, order[i]);
  EXPECT_EQ(t.total, 7);

  const std::string svg = render::per_grasp_svg(t, "gripper2f", "squares");
  const std::regex frame_re("<rect id=\"residual-frame\"[^>]*>");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(svg, m, frame_re));
  const std::string frame = m.str();
  const double x0 = attr(frame, "x"), y0 = attr(frame, "y"), w = attr(frame, "width"), h = attr(frame, "height");
  const double xmin = attr(frame, "data-xmin"), xmax = attr(frame, "data-xmax"), ymin = attr(frame, "data-ymin"), ymax = attr(frame, "data-ymax");
  // The y range holds every residual with a margin; x runs over [-1, n].
  EXPECT_LT(ymin, 0.0005);
  EXPECT_GT(ymax, 0.012);
  EXPECT_EQ(xmin, -1.0);
  EXPECT_EQ(xmax, 6.0);
  // Back from pixels to values: coordinates have 2 decimals, so 0.005 px.
  const double tol_v = 0.006 * (ymax - ymin) / h, tol_i = 0.006 * (xmax - xmin) / w;
  const auto value_at = [&](double y) { return ymax - (y - y0) / h * (ymax - ymin); };
  const auto index_at = [&](double x) { return xmin + (x - x0) / w * (xmax - xmin); };
  const auto circles = group_tags(svg, "residual-baseline");
  const auto squares = group_tags(svg, "residual-optimized");
  ASSERT_EQ(circles.size(), 6u);
  ASSERT_EQ(squares.size(), 6u);
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_NEAR(index_at(attr(circles[i], "cx")), static_cast<double>(i), tol_i);
    EXPECT_NEAR(value_at(attr(circles[i], "cy")), base[i], tol_v) << order[i];
    const double side = attr(squares[i], "width");
    EXPECT_NEAR(index_at(attr(squares[i], "x") + side / 2), static_cast<double>(i), tol_i);
    EXPECT_NEAR(value_at(attr(squares[i], "y") + side / 2), opt[i], tol_v) << order[i];
  }
  // The y tick labels stand at their values: "0.010" at 0.01.
  const std::regex tick_re("<text x=\"([0-9.]+)\" y=\"([0-9.]+)\" font-size=\"10.0\" text-anchor=\"end\">0\\.010</text>");
  ASSERT_TRUE(std::regex_search(svg, m, tick_re));
  EXPECT_NEAR(value_at(std::stod(m[2]) - 3.5), 0.01, tol_v);
}

TEST(PerGraspPlot, StatusCellsAndCountsAtTheActuatorForce) {
  const std::string svg = render::per_grasp_svg(render::read_per_grasp_csv(six_grasps(true)), "gripper2f", "squares");
  // The title counts over every row: glass-1 (not used) is stable in both designs.
  EXPECT_NE(svg.find(">gripper2f: stable grasps at the actuator force: baseline 2, optimized 4 of 7<"), std::string::npos);
  // Plotting order pen-2, pen-1, pen-3, mug-2, mug-1, mug-3 (the _fixed columns).
  const std::vector<std::string> base = {"slip", "slip", "slip", "unbalanced", "stable", "unbalanced"};
  const std::vector<std::string> opt = {"unbalanced", "unbalanced", "slip", "stable", "stable", "stable"};
  const auto b = group_tags(svg, "status-baseline"), o = group_tags(svg, "status-optimized");
  ASSERT_EQ(b.size(), 6u);
  ASSERT_EQ(o.size(), 6u);
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(test::svg_attr(b[i], "fill"), render::status_colour(base[i])) << i;
    EXPECT_EQ(test::svg_attr(o[i], "fill"), render::status_colour(opt[i])) << i;
    if (i + 1 < 6) EXPECT_LT(attr(b[i], "x"), attr(b[i + 1], "x"));  // left to right
  }
  for (const char* line : {">status (at the actuator force)<", ">stable: baseline 1, optimized 3<", ">unbalanced: baseline 2, optimized 2<",
                           ">slip: baseline 3, optimized 1<"})
    EXPECT_NE(svg.find(line), std::string::npos) << line;
  // Stable grasps marked again: one open circle (mug-1), three stars.
  EXPECT_EQ(group_tags(svg, "stable-baseline").size(), 1u);
  EXPECT_EQ(group_tags(svg, "stable-optimized").size(), 3u);
  EXPECT_NE(svg.find(">optimized (squares)<"), std::string::npos);
}

TEST(PerGraspPlot, TensionFreeWhenNoGraspWasJudgedAtTheActuatorForce) {
  const std::string svg = render::per_grasp_svg(render::read_per_grasp_csv(six_grasps(false)), "gripper2f", "norms");
  EXPECT_NE(svg.find(">gripper2f: stable grasps tension free: baseline 3, optimized 4 of 7<"), std::string::npos);
  for (const char* line : {">status (tension free)<", ">stable: baseline 2, optimized 3<", ">unbalanced: baseline 1, optimized 1<",
                           ">slip: baseline 3, optimized 2<"})
    EXPECT_NE(svg.find(line), std::string::npos) << line;
  EXPECT_NE(svg.find(">optimized (norms)<"), std::string::npos);
}

TEST(PerGraspPlot, ABadCsvNamesItsLineAndColumn) {
  const auto message = [](const std::string& csv) {
    try {
      render::read_per_grasp_csv(csv);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message(std::string(kHeader) + "a,mug,1,yes,0.1,x,stable,stable,,,\n"), "per_grasp.csv:2: baseline_residual: 'x' is not a number");
  EXPECT_EQ(message("id,object,used\n"), "per_grasp.csv:1: no column 'optimized_residual'");
  EXPECT_EQ(message(std::string(kHeader) + "a,mug,1\n"), "per_grasp.csv:2: fewer fields than the header");
}

}  // namespace
