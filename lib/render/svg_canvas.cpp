#include "lib/render/svg_canvas.hpp"

#include <cmath>
#include <cstdio>

#include "lib/io/number_format.hpp"
#include "lib/io/xml_escape.hpp"

namespace eigenhand::render {

void Box2::add(const Eigen::Vector2d& p, double r) {
  lo = lo.cwiseMin(p - Eigen::Vector2d::Constant(r));
  hi = hi.cwiseMax(p + Eigen::Vector2d::Constant(r));
}

void Box2::add(const Box2& b) {
  if (b.empty()) return;
  add(b.lo);
  add(b.hi);
}

double text_width(const std::string& text, double font_size) {
  std::size_t chars = 0;
  for (const unsigned char c : text) chars += (c & 0xC0) != 0x80;  // UTF-8: count code points
  return 0.62 * font_size * static_cast<double>(chars);
}

std::string xml_escape(const std::string& text) { return io::xml_escape(text); }

std::string svg_number(double v, int decimals) {
  std::string s = io::format_fixed(v, decimals);
  // "-0.00" and friends: the same point as "0.00", written one way.
  bool zero = true;
  for (const char c : s)
    if (c >= '1' && c <= '9') zero = false;
  if (zero && !s.empty() && s[0] == '-') s.erase(0, 1);
  return s;
}

namespace {
std::string opacity_attr(const char* name, double opacity) {
  if (opacity >= 1.0) return "";
  return std::string(" ") + name + "=\"" + svg_number(opacity, 3) + "\"";
}
}  // namespace

void SvgCanvas::polygon(const Eigen::Vector2d* points, int n, const std::string& fill, double fill_opacity,
                        const std::string& stroke, double stroke_width) {
  body_ += "<polygon points=\"";
  for (int i = 0; i < n; ++i) {
    if (i) body_ += ' ';
    body_ += point(points[i]);
    bounds_.add(points[i], stroke.empty() ? 0.0 : stroke_width / 2);
  }
  body_ += "\" fill=\"" + fill + "\"" + opacity_attr("fill-opacity", fill_opacity);
  if (!stroke.empty()) body_ += " stroke=\"" + stroke + "\"";
  if (!stroke.empty() && stroke_width > 0) body_ += " stroke-width=\"" + svg_number(stroke_width, 3) + "\" stroke-linejoin=\"round\"";
  body_ += "/>\n";
}

void SvgCanvas::line(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const std::string& stroke, double width,
                     double opacity) {
  body_ += "<line x1=\"" + num(a.x()) + "\" y1=\"" + num(a.y()) + "\" x2=\"" + num(b.x()) + "\" y2=\"" + num(b.y()) +
           "\" stroke=\"" + stroke + "\" stroke-width=\"" + svg_number(width, 3) + "\" stroke-linecap=\"round\"" +
           opacity_attr("stroke-opacity", opacity) + "/>\n";
  bounds_.add(a, width / 2);
  bounds_.add(b, width / 2);
}

void SvgCanvas::arrow(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const std::string& colour, double width,
                      double head) {
  const Eigen::Vector2d d = b - a;
  const double len = d.norm();
  if (!(len > 1e-9)) return;
  const Eigen::Vector2d u = d / len, n(-u.y(), u.x());
  const double h = std::min(head, len);
  const Eigen::Vector2d base = b - h * u;
  if (len > h) line(a, base, colour, width);
  const Eigen::Vector2d tri[3] = {b, base + 0.4 * h * n, base - 0.4 * h * n};
  polygon(tri, 3, colour);
}

void SvgCanvas::circle(const Eigen::Vector2d& c, double r, const std::string& fill, const std::string& stroke,
                       double stroke_width) {
  body_ += "<circle cx=\"" + num(c.x()) + "\" cy=\"" + num(c.y()) + "\" r=\"" + svg_number(r, 3) + "\" fill=\"" + fill + "\"";
  if (!stroke.empty()) body_ += " stroke=\"" + stroke + "\" stroke-width=\"" + svg_number(stroke_width, 3) + "\"";
  body_ += "/>\n";
  bounds_.add(c, r + stroke_width / 2);
}

void SvgCanvas::rect(const Eigen::Vector2d& corner, double w, double h, const std::string& fill, const std::string& stroke,
                     double stroke_width) {
  body_ += "<rect x=\"" + num(corner.x()) + "\" y=\"" + num(corner.y()) + "\" width=\"" + num(w) + "\" height=\"" + num(h) +
           "\" fill=\"" + fill + "\"";
  if (!stroke.empty()) body_ += " stroke=\"" + stroke + "\" stroke-width=\"" + svg_number(stroke_width, 3) + "\"";
  body_ += "/>\n";
  bounds_.add(corner, stroke_width / 2);
  bounds_.add(corner + Eigen::Vector2d(w, h), stroke_width / 2);
}

void SvgCanvas::text(const Eigen::Vector2d& at, const std::string& text, double font_size, const std::string& fill,
                     bool middle, bool bold) {
  body_ += "<text x=\"" + num(at.x()) + "\" y=\"" + num(at.y()) + "\" font-size=\"" + svg_number(font_size, 2) + "\"" +
           (middle ? " text-anchor=\"middle\"" : "") + (bold ? " font-weight=\"bold\"" : "") +
           (fill != "black" ? " fill=\"" + fill + "\"" : "") + ">" + xml_escape(text) + "</text>\n";
  const double w = text_width(text, font_size) * (bold ? 1.1 : 1.0);
  const double x0 = middle ? at.x() - w / 2 : at.x();
  bounds_.add(Eigen::Vector2d(x0, at.y() - 0.95 * font_size));  // ascent
  bounds_.add(Eigen::Vector2d(x0 + w, at.y() + 0.25 * font_size));  // descent
}

void SvgCanvas::raw(const std::string& svg, const Box2& covers) {
  body_ += svg;
  bounds_.add(covers);
}

std::string svg_document(double w, double h, const std::string& body, const std::string& title) {
  const std::string W = svg_number(std::ceil(w), 0), H = svg_number(std::ceil(h), 0);
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + W +
         "\" height=\"" + H + "\" viewBox=\"0 0 " + W + " " + H + "\" font-family=\"" + kFontFamily + "\">\n<title>" +
         xml_escape(title) + "</title>\n<rect x=\"0\" y=\"0\" width=\"" + W + "\" height=\"" + H +
         "\" fill=\"#ffffff\"/>\n" + body + "</svg>\n";
}

}  // namespace eigenhand::render
