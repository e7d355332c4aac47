// SVG elements written as text with a fixed number format, and the box
// they cover, so that a picture's view box can hold all of it. Text is
// measured conservatively: a monospace font whose advance is 0.6 em, counted
// as 0.62 em per character, 1.2 em high.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <string>

namespace eigenhand::render {

struct Box2 {
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d hi = Eigen::Vector2d::Constant(-std::numeric_limits<double>::infinity());
  bool empty() const { return !(lo.x() <= hi.x()); }
  void add(const Eigen::Vector2d& p, double r = 0.0);
  void add(const Box2& b);
  double width() const { return empty() ? 0.0 : hi.x() - lo.x(); }
  double height() const { return empty() ? 0.0 : hi.y() - lo.y(); }
};

inline constexpr const char* kFontFamily = "DejaVu Sans Mono, Menlo, Consolas, monospace";
double text_width(const std::string& text, double font_size);  // conservative, user units
std::string xml_escape(const std::string& text);
// A number as an SVG attribute: fixed `decimals` after the point, no "-0".
std::string svg_number(double v, int decimals);

class SvgCanvas {
 public:
  explicit SvgCanvas(int decimals = 2) : decimals_(decimals) {}
  // fill "#rrggbb"; opacity 1 writes no attribute. The stroke, when set, is drawn in `stroke` of `stroke_width`
  // (0: the width the enclosing group sets).
  void polygon(const Eigen::Vector2d* points, int n, const std::string& fill, double fill_opacity = 1.0,
               const std::string& stroke = "", double stroke_width = 0.0);
  void line(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const std::string& stroke, double width,
            double opacity = 1.0);
  // A line with a filled head of `head` user units at b (just the head if shorter than the head).
  void arrow(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const std::string& colour, double width, double head);
  void circle(const Eigen::Vector2d& c, double r, const std::string& fill, const std::string& stroke = "",
              double stroke_width = 0.0);
  void rect(const Eigen::Vector2d& corner, double w, double h, const std::string& fill, const std::string& stroke,
            double stroke_width);
  // (x, y) is the left end of the baseline ("start") or its middle ("middle").
  void text(const Eigen::Vector2d& at, const std::string& text, double font_size, const std::string& fill = "black",
            bool middle = false, bool bold = false);
  void raw(const std::string& svg, const Box2& covers);  // a group already written, and what it covers

  const std::string& body() const { return body_; }
  const Box2& bounds() const { return bounds_; }
  int decimals() const { return decimals_; }
  std::string num(double v) const { return svg_number(v, decimals_); }
  std::string point(const Eigen::Vector2d& p) const { return num(p.x()) + "," + num(p.y()); }

 private:
  int decimals_;
  std::string body_;
  Box2 bounds_;
};

// A whole SVG document of size w x h (view box 0 0 w h) around `body`.
std::string svg_document(double w, double h, const std::string& body, const std::string& title);

}  // namespace eigenhand::render
