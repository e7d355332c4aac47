#include "lib/pool/planar_objects.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "lib/io/strict_yaml.hpp"

namespace eigenhand::pool {
using io::Node;

const char* to_string(PlanarShapeKind k) {
  switch (k) {
    case PlanarShapeKind::circle: return "circle";
    case PlanarShapeKind::ellipse: return "ellipse";
    case PlanarShapeKind::rectangle: return "rectangle";
    case PlanarShapeKind::rounded_rectangle: return "rounded_rectangle";
    case PlanarShapeKind::polygon: return "polygon";
  }
  return "unknown";
}

namespace {

double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

bool valid_name(const std::string& s) {
  if (s.empty() || !(std::isalnum(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  for (const char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.')) return false;
  return true;
}

double positive(const Node& n, const char* what) {
  const double v = n.as_double();
  if (!(v > 0)) n.fail(std::string(what) + " must be positive, got " + n.as_string());
  return v;
}

struct ContactDefaults {
  double friction = 0.8;
  model::ContactModel model = model::ContactModel::soft;
  double torsion = 0.002;
};

// Reads friction / model / torsion keys of `n` over `base`.
ContactDefaults read_contact_defaults(const Node& n, const ContactDefaults& base) {
  ContactDefaults d = base;
  if (const auto f = n.get("friction")) {
    d.friction = f->as_double();
    if (d.friction < 0) f->fail("negative friction coefficient");
  }
  if (const auto m = n.get("model"))
    if (!model::contact_model_from_string(m->as_string(), &d.model)) m->fail("expected pcwf or soft, got '" + m->as_string() + "'");
  if (const auto t = n.get("torsion")) {
    if (d.model != model::ContactModel::soft) t->fail("'torsion' applies to soft contacts only");
    d.torsion = t->as_double();
    if (d.torsion < 0) t->fail("negative torsion");
  }
  return d;
}

PlanarShape read_shape(const Node& obj) {
  PlanarShape s;
  const Node sn = obj.at("shape");
  const std::string kind = sn.as_string();
  static const std::set<std::string> kinds{"circle", "ellipse", "rectangle", "rounded_rectangle", "polygon"};
  if (!kinds.count(kind))
    sn.fail("unknown shape '" + kind + "' (expected circle, ellipse, rectangle, rounded_rectangle or polygon)");
  const Node size = obj.at("size");
  if (kind == "circle") {
    s.kind = PlanarShapeKind::circle;
    size.expect_map({"radius"});
    s.radius = positive(size.at("radius"), "radius");
  } else if (kind == "ellipse" || kind == "rectangle") {
    s.kind = kind == "ellipse" ? PlanarShapeKind::ellipse : PlanarShapeKind::rectangle;
    size.expect_map({"width", "height"});
    s.width = positive(size.at("width"), "width");
    s.height = positive(size.at("height"), "height");
  } else if (kind == "rounded_rectangle") {
    s.kind = PlanarShapeKind::rounded_rectangle;
    size.expect_map({"width", "height", "corner_radius"});
    s.width = positive(size.at("width"), "width");
    s.height = positive(size.at("height"), "height");
    const Node cr = size.at("corner_radius");
    s.corner_radius = cr.as_double();
    if (s.corner_radius < 0) cr.fail("corner_radius must not be negative, got " + cr.as_string());
    if (s.corner_radius > 0.5 * std::min(s.width, s.height))
      cr.fail("corner_radius exceeds half the smaller side (" + std::to_string(0.5 * std::min(s.width, s.height)) + " m)");
  } else {  // polygon
    s.kind = PlanarShapeKind::polygon;
    size.expect_map({"vertices"});
    const Node vn = size.at("vertices");
    for (const Node& v : vn.items()) {
      if (!v.is_sequence() || v.items().size() != 2) v.fail("expected a vertex [x, y]");
      const auto xy = v.items();
      s.vertices.emplace_back(xy[0].as_double(), xy[1].as_double());
    }
    const std::size_t n = s.vertices.size();
    if (n < 3) vn.fail("a polygon needs at least 3 vertices");
    double area = 0;
    for (std::size_t i = 0; i < n; ++i) area += cross2(s.vertices[i], s.vertices[(i + 1) % n]);
    if (area < 0) std::reverse(s.vertices.begin(), s.vertices.end());
    double scale = 0;
    for (const auto& v : s.vertices) scale = std::max(scale, v.norm());
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector2d& a = s.vertices[i];
      const Eigen::Vector2d& b = s.vertices[(i + 1) % n];
      const Eigen::Vector2d& c = s.vertices[(i + 2) % n];
      if (!(cross2(b - a, c - b) > 1e-12 * scale * scale)) vn.fail("polygon is not strictly convex at vertex " + std::to_string((i + 1) % n));
      if (!(cross2(b - a, -a) > 1e-12 * scale * scale))
        vn.fail("the polygon's centre (0, 0) must lie strictly inside it (vertices are given about the centre)");
    }
  }
  return s;
}

PlanarPlacement read_placement(const Node& p) {
  p.expect_map({"x", "y", "on_palm", "rotation", "start"});
  PlanarPlacement out;
  out.line = p.line();
  out.x = p.at("x").as_double();
  if (const auto op = p.get("on_palm")) out.on_palm = op->as_bool();
  if (const auto y = p.get("y")) {
    if (out.on_palm) y->fail("give either 'y' or 'on_palm: true', not both");
    out.y = y->as_double();
  } else if (!out.on_palm) {
    p.fail("a placement needs 'y' (or 'on_palm: true')");
  }
  out.rotation = io::get_double(p, "rotation", 0.0);
  if (const auto st = p.get("start")) {
    auto read_list = [](const Node& l) {
      std::vector<double> v;
      for (const Node& x : l.items()) v.push_back(x.as_double());
      if (v.empty()) l.fail("start posture is empty");
      return v;
    };
    if (st->is_sequence()) {
      out.start[""] = read_list(*st);
    } else if (st->is_map()) {
      for (const auto& [finger, l] : st->entries()) out.start[finger] = read_list(l);
    } else {
      st->fail("expected a list of joint values, or a map finger -> list");
    }
  }
  return out;
}

}  // namespace

PlanarObjects load_planar_objects(const std::string& path) {
  const Node root = Node::load_file(path);
  root.expect_map({"format", "design", "defaults", "objects"});
  const Node fmt = root.at("format");
  if (fmt.as_string() != "eigenhand-objects/1") fmt.fail("unsupported format '" + fmt.as_string() + "' (expected eigenhand-objects/1)");
  PlanarObjects out;
  out.file = path;
  if (const auto d = root.get("design")) {
    out.design = d->as_string();
    out.design_line = d->line();
  }
  ContactDefaults defaults;
  if (const auto d = root.get("defaults")) {
    d->expect_map({"friction", "model", "torsion"});
    defaults = read_contact_defaults(*d, defaults);
  }
  const Node on = root.at("objects");
  std::set<std::string> names;
  for (const Node& o : on.items()) {
    o.expect_map({"name", "shape", "size", "friction", "model", "torsion", "placements"});
    PlanarObject obj;
    obj.line = o.line();
    const Node nn = o.at("name");
    obj.name = nn.as_string();
    if (!valid_name(obj.name)) nn.fail("object name '" + obj.name + "' must be letters, digits, '_', '-' or '.'");
    if (!names.insert(obj.name).second) nn.fail("duplicate object name '" + obj.name + "'");
    obj.shape = read_shape(o);
    const ContactDefaults c = read_contact_defaults(o, defaults);
    obj.friction = c.friction;
    obj.model = c.model;
    obj.torsion = c.torsion;
    const Node pn = o.at("placements");
    for (const Node& p : pn.items()) obj.placements.push_back(read_placement(p));
    if (obj.placements.empty()) pn.fail("object '" + obj.name + "' has no placements");
    out.objects.push_back(std::move(obj));
  }
  if (out.objects.empty()) on.fail("the file lists no objects");
  return out;
}

// ---------------------------------------------------------------------------
// Geometry

namespace {

double point_segment_distance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d d = b - a;
  const double l2 = d.squaredNorm();
  double t = l2 > 0 ? (p - a).dot(d) / l2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return (a + t * d - p).norm();
}

// Eberly, "Distance from a point to an ellipse, an ellipsoid, or a
// hyperellipsoid" (Geometric Tools, 2013): e0 >= e1 > 0, y0, y1 >= 0.
double get_root(double r0, double z0, double z1, double g) {
  const double n0 = r0 * z0;
  double s0 = z1 - 1.0;
  double s1 = g < 0 ? 0.0 : std::hypot(n0, z1) - 1.0;
  double s = 0.0;
  for (int i = 0; i < 1100; ++i) {
    s = 0.5 * (s0 + s1);
    if (s == s0 || s == s1) break;
    const double ratio0 = n0 / (s + r0), ratio1 = z1 / (s + 1.0);
    const double gg = ratio0 * ratio0 + ratio1 * ratio1 - 1.0;
    if (gg > 0) s0 = s;
    else if (gg < 0) s1 = s;
    else break;
  }
  return s;
}

double distance_point_ellipse(double e0, double e1, double y0, double y1) {
  if (y1 > 0) {
    if (y0 > 0) {
      const double z0 = y0 / e0, z1 = y1 / e1;
      const double g = z0 * z0 + z1 * z1 - 1.0;
      if (g == 0) return 0.0;
      const double r0 = (e0 / e1) * (e0 / e1);
      const double sbar = get_root(r0, z0, z1, g);
      const double x0 = r0 * y0 / (sbar + r0), x1 = y1 / (sbar + 1.0);
      return std::hypot(x0 - y0, x1 - y1);
    }
    return std::abs(y1 - e1);
  }
  const double numer0 = e0 * y0, denom0 = e0 * e0 - e1 * e1;
  if (numer0 < denom0) {
    const double xde0 = numer0 / denom0;
    const double x0 = e0 * xde0, x1 = e1 * std::sqrt(std::max(0.0, 1.0 - xde0 * xde0));
    return std::hypot(x0 - y0, x1);
  }
  return std::abs(y0 - e0);
}

}  // namespace

double convex_separation(const Polygon2& p, const Polygon2& q) {
  auto edges_of = [](const Polygon2& poly, std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>>& out) {
    out.clear();
    const std::size_t n = poly.size();
    if (n < 2) return;
    const std::size_t m = n == 2 ? 1 : n;
    for (std::size_t i = 0; i < m; ++i) out.emplace_back(poly[i], poly[(i + 1) % n]);
  };
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> ep, eq;
  edges_of(p, ep);
  edges_of(q, eq);
  double min_overlap = std::numeric_limits<double>::infinity();
  bool separated = false;
  auto test_axis = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    const Eigen::Vector2d d = b - a;
    const double len = d.norm();
    if (!(len > 0)) return;
    const Eigen::Vector2d n(d.y() / len, -d.x() / len);
    double pmin = std::numeric_limits<double>::infinity(), pmax = -pmin, qmin = pmin, qmax = -pmin;
    for (const auto& v : p) {
      const double s = n.dot(v);
      pmin = std::min(pmin, s);
      pmax = std::max(pmax, s);
    }
    for (const auto& v : q) {
      const double s = n.dot(v);
      qmin = std::min(qmin, s);
      qmax = std::max(qmax, s);
    }
    const double overlap = std::min(pmax - qmin, qmax - pmin);
    if (overlap < 0) separated = true;
    min_overlap = std::min(min_overlap, overlap);
  };
  for (const auto& [a, b] : ep) test_axis(a, b);
  for (const auto& [a, b] : eq) test_axis(a, b);
  if (!separated) return -min_overlap;
  double d = std::numeric_limits<double>::infinity();
  for (const auto& v : p)
    for (const auto& [a, b] : eq) d = std::min(d, point_segment_distance(v, a, b));
  for (const auto& v : q)
    for (const auto& [a, b] : ep) d = std::min(d, point_segment_distance(v, a, b));
  return d;
}

PlacedShape::PlacedShape(const PlanarShape& shape, const Eigen::Vector2d& centre, double rotation)
    : shape_(shape), centre_(centre), rotation_(rotation) {
  const double c = std::cos(rotation), s = std::sin(rotation);
  rot_ << c, -s, s, c;
  Polygon2 local;
  switch (shape.kind) {
    case PlanarShapeKind::circle:
      local = {Eigen::Vector2d::Zero()};
      radius_ = shape.radius;
      break;
    case PlanarShapeKind::ellipse:
      local = {Eigen::Vector2d::Zero()};
      radius_ = 0.0;  // not used: separation() works in the normalized frame
      break;
    case PlanarShapeKind::rectangle:
    case PlanarShapeKind::rounded_rectangle: {
      const double rc = shape.kind == PlanarShapeKind::rectangle ? 0.0 : shape.corner_radius;
      const double a = 0.5 * shape.width - rc, b = 0.5 * shape.height - rc;
      local = {{-a, -b}, {a, -b}, {a, b}, {-a, b}};
      // Degenerate cores (a stadium's segment, a disc's point): drop repeats.
      Polygon2 unique;
      for (const auto& v : local)
        if (std::none_of(unique.begin(), unique.end(), [&](const Eigen::Vector2d& u) { return (u - v).norm() <= 1e-15; }))
          unique.push_back(v);
      local = unique;
      radius_ = rc;
      break;
    }
    case PlanarShapeKind::polygon:
      local = shape.vertices;
      radius_ = 0.0;
      break;
  }
  for (const auto& v : local) core_.push_back(centre_ + rot_ * v);
}

double PlacedShape::signed_distance(const Eigen::Vector2d& p) const {
  const Eigen::Vector2d q = rot_.transpose() * (p - centre_);
  switch (shape_.kind) {
    case PlanarShapeKind::circle: return q.norm() - shape_.radius;
    case PlanarShapeKind::ellipse: {
      double e0 = 0.5 * shape_.width, e1 = 0.5 * shape_.height, y0 = std::abs(q.x()), y1 = std::abs(q.y());
      if (e0 < e1) {
        std::swap(e0, e1);
        std::swap(y0, y1);
      }
      const double d = distance_point_ellipse(e0, e1, y0, y1);
      const double inside = (y0 / e0) * (y0 / e0) + (y1 / e1) * (y1 / e1) - 1.0;
      return inside < 0 ? -d : d;
    }
    case PlanarShapeKind::rectangle:
    case PlanarShapeKind::rounded_rectangle: {
      const double rc = shape_.kind == PlanarShapeKind::rectangle ? 0.0 : shape_.corner_radius;
      const Eigen::Vector2d e(0.5 * shape_.width - rc, 0.5 * shape_.height - rc);
      const Eigen::Vector2d d = q.cwiseAbs() - e;
      const double outside = d.cwiseMax(0.0).norm();
      const double inside = std::min(std::max(d.x(), d.y()), 0.0);
      return outside + inside - rc;
    }
    case PlanarShapeKind::polygon: {
      const auto& v = shape_.vertices;
      const std::size_t n = v.size();
      double d = std::numeric_limits<double>::infinity();
      bool inside = true;
      for (std::size_t i = 0; i < n; ++i) {
        const Eigen::Vector2d& a = v[i];
        const Eigen::Vector2d& b = v[(i + 1) % n];
        d = std::min(d, point_segment_distance(q, a, b));
        if (cross2(b - a, q - a) < 0) inside = false;
      }
      return inside ? -d : d;
    }
  }
  return 0.0;
}

double PlacedShape::support_value(const Eigen::Vector2d& u) const {
  if (shape_.kind == PlanarShapeKind::ellipse) {
    const Eigen::Vector2d m = rot_.transpose() * u;
    const double a = 0.5 * shape_.width, b = 0.5 * shape_.height;
    return u.dot(centre_) + std::sqrt(a * a * m.x() * m.x() + b * b * m.y() * m.y());
  }
  double h = -std::numeric_limits<double>::infinity();
  for (const auto& v : core_) h = std::max(h, u.dot(v));
  return h + radius_ * u.norm();
}

std::vector<Eigen::Vector2d> PlacedShape::support_points(const Eigen::Vector2d& u, double flat_tolerance) const {
  const Eigen::Vector2d n = u.normalized();
  if (shape_.kind == PlanarShapeKind::ellipse) {
    const Eigen::Vector2d m = rot_.transpose() * n;
    const double a = 0.5 * shape_.width, b = 0.5 * shape_.height;
    const Eigen::Vector2d local = Eigen::Vector2d(a * a * m.x(), b * b * m.y()) / std::sqrt(a * a * m.x() * m.x() + b * b * m.y() * m.y());
    return {centre_ + rot_ * local};
  }
  double h = -std::numeric_limits<double>::infinity();
  for (const auto& v : core_) h = std::max(h, n.dot(v));
  const Eigen::Vector2d t(-n.y(), n.x());
  const Eigen::Vector2d* lo = nullptr;
  const Eigen::Vector2d* hi = nullptr;
  for (const auto& v : core_) {
    if (n.dot(v) < h - flat_tolerance) continue;
    if (!lo || t.dot(v) < t.dot(*lo)) lo = &v;
    if (!hi || t.dot(v) > t.dot(*hi)) hi = &v;
  }
  if (lo == hi || (*hi - *lo).norm() <= flat_tolerance) return {*lo + radius_ * n};
  return {*lo + radius_ * n, *hi + radius_ * n};
}

double PlacedShape::separation(const Polygon2& q) const {
  if (shape_.kind == PlanarShapeKind::ellipse) {
    // In the frame where the ellipse is the unit disc (an affine map keeps
    // convexity, orientation and the contact/overlap relation).
    const double a = 0.5 * shape_.width, b = 0.5 * shape_.height;
    Polygon2 qn;
    qn.reserve(q.size());
    for (const auto& v : q) {
      const Eigen::Vector2d l = rot_.transpose() * (v - centre_);
      qn.emplace_back(l.x() / a, l.y() / b);
    }
    return convex_separation({Eigen::Vector2d::Zero()}, qn) - 1.0;
  }
  return convex_separation(core_, q) - radius_;
}

}  // namespace eigenhand::pool
