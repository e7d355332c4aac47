#include "lib/render/svg_raster.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <optional>
#include <vector>

#include "lib/parallel/parallel_for.hpp"
#include "lib/render/coverage_raster.hpp"
#include "lib/render/glyph_outlines.hpp"
#include "lib/render/png_write.hpp"
#include "lib/render/stroke_outline.hpp"

namespace eigenhand::render {

SvgFonts::SvgFonts(std::string folder) : folder_(std::move(folder)) {}
SvgFonts::~SvgFonts() = default;

GlyphOutlines& SvgFonts::face(bool bold) {
  auto& f = faces_[bold ? 1 : 0];
  if (!f) {
    const std::string file = folder_ + (bold ? "/DejaVuSansMono-Bold.ttf" : "/DejaVuSansMono.ttf");
    if (!std::filesystem::is_regular_file(file)) throw SvgNotCovered("the font " + file + " is not installed (fonts-dejavu-core)", true);
    f = std::make_unique<GlyphOutlines>(file);
  }
  return *f;
}

namespace {

constexpr double kCurveTolerance = 0.01;  // px: circles and joins within this of true circles
constexpr double kGlyphTolerance = 0.02;  // px: glyph curves

using Attributes = std::vector<std::pair<std::string, std::string>>;

// Rows per band: the bands are drawn and compressed on parallel threads; their count depends on the picture's
// height only, so that the bytes do not depend on the threads. 64 rows split optimize's 700-row plot into 11
// bands, which two threads share more evenly than 6 bands of 128 (its drawing 12 -> 9 ms, the same pixels,
// docs/speed-targets.md); 32 was slower again (each band goes over every shape).
constexpr int kBandRows = 64;

struct Shape {
  std::vector<Contour> contours;  // pixels
  Colour colour;
};

// The inherited settings of the element being drawn.
struct Style {
  std::optional<Colour> fill = Colour{};  // black
  std::optional<Colour> stroke;           // none
  double fill_opacity = 1, stroke_opacity = 1, stroke_width = 1, font_size = 16;
  LineCap cap = LineCap::butt;
  LineJoin join = LineJoin::miter;
  bool bold = false;
  std::string anchor = "start";
  Eigen::Affine2d transform = Eigen::Affine2d::Identity();
};

[[noreturn]] void not_covered(const std::string& what) { throw SvgNotCovered(what); }

double number(const std::string& s, const std::string& what) {
  double v = 0;
  const char* end = s.data() + s.size();
  const auto r = std::from_chars(s.data(), end, v);
  if (r.ec != std::errc() || r.ptr != end || !std::isfinite(v)) not_covered(what + ": '" + s + "' is not a plain number");
  return v;
}

// Numbers separated by spaces and/or commas.
std::vector<double> numbers(const std::string& s, const std::string& what) {
  std::vector<double> out;
  for (std::size_t i = 0; i < s.size();) {
    if (s[i] == ' ' || s[i] == ',' || s[i] == '\n' || s[i] == '\t') {
      ++i;
      continue;
    }
    double v = 0;
    const auto r = std::from_chars(s.data() + i, s.data() + s.size(), v);
    if (r.ec != std::errc() || !std::isfinite(v)) not_covered(what + ": '" + s + "' is not a list of numbers");
    out.push_back(v);
    i = static_cast<std::size_t>(r.ptr - s.data());
  }
  return out;
}

std::optional<Colour> colour(const std::string& s) {
  if (s == "none") return std::nullopt;
  const auto hex = [&](std::size_t at, std::size_t len) {
    unsigned v = 0;
    const auto r = std::from_chars(s.data() + at, s.data() + at + len, v, 16);
    if (r.ec != std::errc() || r.ptr != s.data() + at + len) not_covered("colour '" + s + "'");
    return len == 1 ? v * 17 : v;
  };
  if (s.size() == 7 && s[0] == '#') return Colour{hex(1, 2) / 255.0, hex(3, 2) / 255.0, hex(5, 2) / 255.0, 1};
  if (s.size() == 4 && s[0] == '#') return Colour{hex(1, 1) / 255.0, hex(2, 1) / 255.0, hex(3, 1) / 255.0, 1};
  if (s == "black") return Colour{0, 0, 0, 1};
  if (s == "white") return Colour{1, 1, 1, 1};
  not_covered("colour '" + s + "'");
}

Eigen::Affine2d transform_list(const std::string& s) {
  Eigen::Affine2d t = Eigen::Affine2d::Identity();
  std::size_t i = 0;
  while (true) {
    while (i < s.size() && (s[i] == ' ' || s[i] == ',')) ++i;
    if (i >= s.size()) return t;
    const std::size_t open = s.find('(', i), close = s.find(')', i);
    if (open == std::string::npos || close == std::string::npos || close < open) not_covered("transform '" + s + "'");
    std::string name = s.substr(i, open - i);
    while (!name.empty() && name.back() == ' ') name.pop_back();
    const std::vector<double> a = numbers(s.substr(open + 1, close - open - 1), "transform");
    Eigen::Affine2d f = Eigen::Affine2d::Identity();
    if (name == "translate" && (a.size() == 1 || a.size() == 2)) {
      f.translate(Eigen::Vector2d(a[0], a.size() == 2 ? a[1] : 0.0));
    } else if (name == "scale" && (a.size() == 1 || a.size() == 2)) {
      f.scale(Eigen::Vector2d(a[0], a.size() == 2 ? a[1] : a[0]));
    } else if (name == "rotate" && (a.size() == 1 || a.size() == 3)) {
      const Eigen::Vector2d c = a.size() == 3 ? Eigen::Vector2d(a[1], a[2]) : Eigen::Vector2d::Zero();
      f.translate(c).rotate(a[0] * M_PI / 180.0).translate(-c);
    } else if (name == "matrix" && a.size() == 6) {
      f.matrix() << a[0], a[2], a[4], a[1], a[3], a[5], 0, 0, 1;
    } else {
      not_covered("transform '" + s + "'");
    }
    t = t * f;
    i = close + 1;
  }
}

// Sets what a presentation attribute says; false if `name` is not one.
bool presentation(Style& st, const std::string& name, const std::string& v) {
  if (name == "fill") st.fill = colour(v);
  else if (name == "stroke") st.stroke = colour(v);
  else if (name == "fill-opacity") st.fill_opacity = std::clamp(number(v, name), 0.0, 1.0);
  else if (name == "stroke-opacity") st.stroke_opacity = std::clamp(number(v, name), 0.0, 1.0);
  else if (name == "stroke-width") st.stroke_width = number(v, name);
  else if (name == "font-size") st.font_size = number(v, name);
  else if (name == "transform") st.transform = st.transform * transform_list(v);
  else if (name == "stroke-linecap") {
    if (v == "butt") st.cap = LineCap::butt;
    else if (v == "round") st.cap = LineCap::round;
    else if (v == "square") st.cap = LineCap::square;
    else not_covered(name + " '" + v + "'");
  } else if (name == "stroke-linejoin") {
    if (v == "miter") st.join = LineJoin::miter;
    else if (v == "round") st.join = LineJoin::round;
    else if (v == "bevel") st.join = LineJoin::bevel;
    else not_covered(name + " '" + v + "'");
  } else if (name == "font-weight") {
    if (v == "bold" || v == "700") st.bold = true;
    else if (v == "normal" || v == "400") st.bold = false;
    else not_covered(name + " '" + v + "'");
  } else if (name == "text-anchor") {
    if (v != "start" && v != "middle" && v != "end") not_covered(name + " '" + v + "'");
    st.anchor = v;
  } else if (name == "font-family") {
    if (v.rfind("DejaVu Sans Mono", 0) != 0) not_covered("font-family '" + v + "'");
  } else {
    return false;
  }
  return true;
}

// The elements drawn and the attributes that place them; nullptr for another element.
const std::vector<std::string>* geometry_attributes(const std::string& element) {
  static const std::vector<std::pair<std::string, std::vector<std::string>>> kElements = {
      {"svg", {"width", "height", "viewBox"}}, {"g", {}}, {"title", {}}, {"desc", {}},
      {"rect", {"x", "y", "width", "height"}}, {"circle", {"cx", "cy", "r"}}, {"line", {"x1", "y1", "x2", "y2"}},
      {"polygon", {"points"}}, {"polyline", {"points"}}, {"text", {"x", "y"}}};
  for (const auto& [name, attributes] : kElements)
    if (name == element) return &attributes;
  return nullptr;
}

bool ignored(const std::string& name) {
  return name == "id" || name == "class" || name.rfind("data-", 0) == 0 || name == "xmlns" || name.rfind("xmlns:", 0) == 0 ||
         name == "version";
}

std::string decode_entities(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] != '&') {
      out += s[i];
      continue;
    }
    const std::size_t end = s.find(';', i);
    if (end == std::string::npos) not_covered("a bare '&' in text");
    const std::string e = s.substr(i + 1, end - i - 1);
    if (e == "amp") out += '&';
    else if (e == "lt") out += '<';
    else if (e == "gt") out += '>';
    else if (e == "quot") out += '"';
    else if (e == "apos") out += '\'';
    else not_covered("the entity &" + e + ";");
    i = end;
  }
  return out;
}

// SVG's default white-space handling: newlines dropped, tabs as spaces, runs of spaces as one, no space at the ends.
std::string collapse_spaces(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '\n' || c == '\r') continue;
    if (c == '\t') c = ' ';
    if (c == ' ' && (out.empty() || out.back() == ' ')) continue;
    out += c;
  }
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return out;
}

struct Tag {
  std::string name;
  Attributes attributes;
  bool closing = false, empty = false;
};

// The tags of `svg` in order, each with the character data before it.
class Tags {
 public:
  explicit Tags(const std::string& s) : s_(s) {}
  // The next tag (false at the end); `text` gets the character data before it.
  bool next(Tag& t, std::string& text) {
    while (true) {
      const std::size_t open = s_.find('<', at_);
      if (open == std::string::npos) {
        text = s_.substr(at_);
        return false;
      }
      text = s_.substr(at_, open - at_);
      if (s_.compare(open, 4, "<!--") == 0) {
        const std::size_t end = s_.find("-->", open);
        if (end == std::string::npos) not_covered("an unclosed comment");
        at_ = end + 3;
        continue;
      }
      if (s_.compare(open, 2, "<?") == 0) {
        const std::size_t end = s_.find("?>", open);
        if (end == std::string::npos) not_covered("an unclosed declaration");
        at_ = end + 2;
        continue;
      }
      if (s_.compare(open, 2, "<!") == 0) not_covered("a DOCTYPE or CDATA section");
      parse_tag(open, t);
      return true;
    }
  }

 private:
  void parse_tag(std::size_t open, Tag& t) {
    t = Tag{};
    std::size_t i = open + 1;
    if (i < s_.size() && s_[i] == '/') t.closing = true, ++i;
    const std::size_t name_end = s_.find_first_of(" \t\r\n/>", i);
    if (name_end == std::string::npos) not_covered("an unclosed tag");
    t.name = s_.substr(i, name_end - i);
    i = name_end;
    while (true) {
      while (i < s_.size() && std::isspace(static_cast<unsigned char>(s_[i]))) ++i;
      if (i >= s_.size()) not_covered("an unclosed tag");
      if (s_[i] == '>') break;
      if (s_[i] == '/') {
        t.empty = true;
        ++i;
        continue;
      }
      const std::size_t eq = s_.find('=', i);
      if (eq == std::string::npos || eq + 1 >= s_.size() || (s_[eq + 1] != '"' && s_[eq + 1] != '\'')) not_covered("an attribute without a quoted value");
      const std::size_t close = s_.find(s_[eq + 1], eq + 2);
      if (close == std::string::npos) not_covered("an unclosed attribute value");
      std::string name = s_.substr(i, eq - i);
      while (!name.empty() && std::isspace(static_cast<unsigned char>(name.back()))) name.pop_back();
      t.attributes.emplace_back(name, decode_entities(s_.substr(eq + 2, close - eq - 2)));
      i = close + 1;
    }
    at_ = i + 1;
  }

  const std::string& s_;
  std::size_t at_ = 0;
};

class Drawing {
 public:
  explicit Drawing(SvgFonts& fonts) : fonts_(fonts) {}

  // The regions to paint, in order.
  std::vector<Shape> run(const std::string& svg) {
    Tags tags(svg);
    Tag t;
    std::string text;
    std::vector<Style> styles;
    std::vector<std::string> open;  // the elements open, innermost last
    while (tags.next(t, text)) {
      const bool in_text = !open.empty() && open.back() == "text";
      if (in_text) pending_text_ += text;
      else if (!open.empty() && open.back() != "title" && open.back() != "desc" && collapse_spaces(text) != "")
        not_covered("character data outside <text>");
      if (t.closing) {
        if (open.empty() || open.back() != t.name) not_covered("</" + t.name + "> closes nothing open");
        if (t.name == "text") draw_text(styles.back());
        open.pop_back();
        styles.pop_back();
        continue;
      }
      if (in_text) not_covered("<" + t.name + "> inside <text>");
      if (open.empty() != (t.name == "svg")) not_covered("<" + t.name + "> outside <svg>, or an <svg> inside");
      if (!open.empty() && (open.back() == "title" || open.back() == "desc")) not_covered("markup inside <" + open.back() + ">");
      Style st = styles.empty() ? Style{} : styles.back();
      element(t, st);
      if (!t.empty) {
        open.push_back(t.name);
        styles.push_back(st);
        if (t.name == "text") pending_text_.clear();
      } else if (t.name == "text") {
        pending_text_.clear();
      }
    }
    if (!open.empty()) not_covered("<" + open.back() + "> is not closed");
    if (!width_) not_covered("no <svg> element");
    return std::move(shapes_);
  }
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  double attr(const Tag& t, const std::string& name, double fallback) const {
    for (const auto& [k, v] : t.attributes)
      if (k == name) return number(v, "<" + t.name + "> " + name);
    return fallback;
  }

  // The element's own attributes into `st`, then what it draws.
  void element(const Tag& t, Style& st) {
    const std::vector<std::string>* geometry = geometry_attributes(t.name);
    if (!geometry) not_covered("the element <" + t.name + ">");
    for (const auto& [k, v] : t.attributes) {
      if (ignored(k) || std::find(geometry->begin(), geometry->end(), k) != geometry->end()) continue;
      if (!presentation(st, k, v)) not_covered("the attribute " + k + " of <" + t.name + ">");
    }
    if (t.name == "svg") return start_picture(t, st);
    if (!width_) not_covered("<" + t.name + "> before <svg>");
    if (t.name == "rect") {
      const Eigen::Vector2d c(attr(t, "x", 0), attr(t, "y", 0));
      const double w = attr(t, "width", 0), h = attr(t, "height", 0);
      if (!(w > 0 && h > 0)) return;
      paint_fill(st, {{c, c + Eigen::Vector2d(w, 0), c + Eigen::Vector2d(w, h), c + Eigen::Vector2d(0, h)}});
      if (st.stroke) paint_stroke(st, stroke_rect(c, w, h, st.stroke_width, st.join, tolerance(st)));
    } else if (t.name == "circle") {
      const Eigen::Vector2d c(attr(t, "cx", 0), attr(t, "cy", 0));
      const double r = attr(t, "r", 0);
      if (!(r > 0)) return;
      paint_fill(st, {circle_contour(c, r, tolerance(st))});
      if (st.stroke) paint_stroke(st, stroke_circle(c, r, st.stroke_width, tolerance(st)));
    } else if (t.name == "line") {
      if (st.stroke)
        paint_stroke(st, stroke_path({{attr(t, "x1", 0), attr(t, "y1", 0)}, {attr(t, "x2", 0), attr(t, "y2", 0)}}, false,
                                     st.stroke_width, st.cap, st.join, tolerance(st)));
    } else if (t.name == "polygon" || t.name == "polyline") {
      std::string list;
      for (const auto& [k, v] : t.attributes)
        if (k == "points") list = v;
      const std::vector<double> xy = numbers(list, "points");
      if (xy.size() % 2) not_covered("an odd count of coordinates in points");
      std::vector<Eigen::Vector2d> p;
      for (std::size_t i = 0; i + 1 < xy.size(); i += 2) p.emplace_back(xy[i], xy[i + 1]);
      if (p.size() < 2) return;
      paint_fill(st, {p});
      if (st.stroke) paint_stroke(st, stroke_path(p, t.name == "polygon", st.stroke_width, st.cap, st.join, tolerance(st)));
    } else if (t.name == "text") {
      text_at_ = Eigen::Vector2d(attr(t, "x", 0), attr(t, "y", 0));
      if (st.stroke) not_covered("stroked text");
    }
  }

  void start_picture(const Tag& t, Style& st) {
    const double w = attr(t, "width", -1), h = attr(t, "height", -1);
    if (!(w >= 1 && h >= 1 && w <= 8192 && h <= 8192 && w == std::floor(w) && h == std::floor(h)))
      not_covered("<svg> width and height not whole numbers of pixels (1 to 8192)");
    for (const auto& [k, v] : t.attributes)
      if (k == "viewBox") {
        const std::vector<double> b = numbers(v, "viewBox");
        if (b.size() != 4 || !(b[2] > 0 && b[3] > 0)) not_covered("viewBox '" + v + "'");
        // preserveAspectRatio's default, xMidYMid meet: one scale, the box centred.
        const double s = std::min(w / b[2], h / b[3]);
        st.transform = Eigen::Translation2d((w - s * b[2]) / 2, (h - s * b[3]) / 2) * Eigen::Scaling(s) * Eigen::Translation2d(-b[0], -b[1]);
      }
    width_ = static_cast<int>(w);
    height_ = static_cast<int>(h);
  }

  // User units per pixel along the transform (its mean scale), for the tolerances.
  static double tolerance(const Style& st) {
    const double scale = std::sqrt(std::abs(st.transform.linear().determinant()));
    return kCurveTolerance / std::max(scale, 1e-9);
  }

  void paint(const Style& st, std::vector<Contour> contours, Colour c, double opacity) {
    for (auto& contour : contours)
      for (auto& p : contour) p = st.transform * p;
    c.a *= opacity;
    shapes_.push_back({std::move(contours), c});
  }
  void paint_fill(const Style& st, std::vector<Contour> contours) {
    if (st.fill) paint(st, std::move(contours), *st.fill, st.fill_opacity);
  }
  void paint_stroke(const Style& st, std::vector<Contour> contours) { paint(st, std::move(contours), *st.stroke, st.stroke_opacity); }

  void draw_text(const Style& st) {
    const std::string text = collapse_spaces(decode_entities(pending_text_));
    pending_text_.clear();
    if (text.empty() || !st.fill) return;
    GlyphOutlines& face = fonts_.face(st.bold);
    for (const char32_t c : utf8_code_points(text))
      if (!face.has_glyph(c)) not_covered("a character the font lacks (U+" + std::to_string(static_cast<unsigned long>(c)) + ")");
    const double advance = face.advance(text, st.font_size);
    const double shift = st.anchor == "middle" ? -advance / 2 : st.anchor == "end" ? -advance : 0.0;
    const Eigen::Affine2d at = st.transform * Eigen::Translation2d(text_at_.x() + shift, text_at_.y());
    std::vector<Contour> contours = face.contours(text, st.font_size, at, kGlyphTolerance);
    Colour c = *st.fill;
    c.a *= st.fill_opacity;
    shapes_.push_back({std::move(contours), c});
  }

  SvgFonts& fonts_;
  int width_ = 0, height_ = 0;
  std::vector<Shape> shapes_;
  std::string pending_text_;
  Eigen::Vector2d text_at_ = Eigen::Vector2d::Zero();
};

}  // namespace

std::string rasterize_svg(const std::string& svg, SvgFonts& fonts, int threads) {
  Drawing d(fonts);
  const std::vector<Shape> shapes = d.run(svg);
  const int w = d.width(), h = d.height(), bands = (h + kBandRows - 1) / kBandRows;
  std::vector<std::vector<std::uint8_t>> pixels(static_cast<std::size_t>(bands));
  const auto rows = [&](std::size_t b) { return std::min(kBandRows, h - static_cast<int>(b) * kBandRows); };
  parallel::parallel_for(static_cast<std::size_t>(bands), threads, [&](std::size_t b, int) {
    CoveragePicture band(w, rows(b), static_cast<int>(b) * kBandRows);
    for (const Shape& s : shapes) band.fill(s.contours, s.colour);
    pixels[b] = band.rgba();
  });
  bool opaque = true;
  for (const auto& p : pixels)
    for (std::size_t i = 3; i < p.size() && opaque; i += 4) opaque = p[i] == 255;
  const int channels = opaque ? 3 : 4;
  std::vector<PngBand> encoded(static_cast<std::size_t>(bands));
  parallel::parallel_for(static_cast<std::size_t>(bands), threads, [&](std::size_t b, int) {
    const std::uint8_t* above = b ? pixels[b - 1].data() + (pixels[b - 1].size() - static_cast<std::size_t>(w) * 4) : nullptr;
    encoded[b] = png_band(pixels[b].data(), w, rows(b), channels, above, b + 1 == static_cast<std::size_t>(bands));
  });
  return png_from_bands(w, h, channels, encoded);
}

}  // namespace eigenhand::render
