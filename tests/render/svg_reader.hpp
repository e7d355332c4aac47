// A reader of the SVG the renderer writes, for tests: the view box, and the
// absolute position of every point of polygons, lines, circles and text
// (each group's translate applied), grouped by the view they are in.
#pragma once

#include <Eigen/Core>
#include <cstdio>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace eigenhand::test {

struct SvgPoints {
  double width = 0, height = 0;  // view box "0 0 W H"
  std::map<std::string, std::vector<Eigen::Vector2d>> polygons;  // opaque ones, by data-view ("" outside a view)
  std::map<std::string, std::vector<Eigen::Vector2d>> circles;   // centres
  std::vector<Eigen::Vector2d> all;                              // every point, text anchors included
};

inline std::string svg_attr(const std::string& tag, const std::string& name) {
  const std::regex re("\\s" + name + "=\"([^\"]*)\"");
  std::smatch m;
  return std::regex_search(tag, m, re) ? m[1].str() : "";
}

inline SvgPoints read_svg_points(const std::string& svg) {
  SvgPoints out;
  std::vector<std::pair<Eigen::Vector2d, std::string>> stack{{Eigen::Vector2d::Zero(), ""}};
  std::size_t pos = 0;
  while ((pos = svg.find('<', pos)) != std::string::npos) {
    const std::size_t end = svg.find('>', pos);
    const std::string tag = svg.substr(pos, end - pos + 1);
    pos = end;
    const Eigen::Vector2d offset = stack.back().first;
    const std::string view = stack.back().second;
    if (tag.rfind("<svg", 0) == 0) {
      const std::string vb = svg_attr(tag, "viewBox");
      double x0, y0;
      std::sscanf(vb.c_str(), "%lf %lf %lf %lf", &x0, &y0, &out.width, &out.height);
    } else if (tag.rfind("<g", 0) == 0) {
      Eigen::Vector2d t = offset;
      const std::string tr = svg_attr(tag, "transform");
      double x = 0, y = 0;
      if (std::sscanf(tr.c_str(), "translate(%lf %lf)", &x, &y) == 2) t += Eigen::Vector2d(x, y);
      const std::string v = svg_attr(tag, "data-view");
      stack.emplace_back(t, v.empty() ? view : v);
    } else if (tag.rfind("</g", 0) == 0) {
      stack.pop_back();
    } else if (tag.rfind("<polygon", 0) == 0) {
      std::string pts = svg_attr(tag, "points");
      for (char& c : pts)
        if (c == ',') c = ' ';
      std::istringstream in(pts);
      double x, y;
      const bool opaque = svg_attr(tag, "fill-opacity").empty();  // translucent: a friction cone's fan
      while (in >> x >> y) {
        if (opaque) out.polygons[view].push_back(offset + Eigen::Vector2d(x, y));
        out.all.push_back(offset + Eigen::Vector2d(x, y));
      }
    } else if (tag.rfind("<line", 0) == 0) {
      out.all.push_back(offset + Eigen::Vector2d(std::stod(svg_attr(tag, "x1")), std::stod(svg_attr(tag, "y1"))));
      out.all.push_back(offset + Eigen::Vector2d(std::stod(svg_attr(tag, "x2")), std::stod(svg_attr(tag, "y2"))));
    } else if (tag.rfind("<circle", 0) == 0) {
      out.circles[view].push_back(offset + Eigen::Vector2d(std::stod(svg_attr(tag, "cx")), std::stod(svg_attr(tag, "cy"))));
      out.all.push_back(out.circles[view].back());
    } else if (tag.rfind("<text", 0) == 0 || (tag.rfind("<rect", 0) == 0 && svg_attr(tag, "x") != "")) {
      out.all.push_back(offset + Eigen::Vector2d(std::stod(svg_attr(tag, "x")), std::stod(svg_attr(tag, "y"))));
    }
  }
  return out;
}

}  // namespace eigenhand::test
