#include "lib/render/stroke_outline.hpp"

#include <algorithm>
#include <cmath>

namespace eigenhand::render {
namespace {

constexpr double kMiterLimit = 4.0;  // SVG's default stroke-miterlimit

void push_positive(std::vector<Contour>& out, Contour c) {
  if (c.size() < 3) return;
  if (signed_area2(c) < 0) std::reverse(c.begin(), c.end());
  out.push_back(std::move(c));
}

Eigen::Vector2d normal(const Eigen::Vector2d& d) { return {-d.y(), d.x()}; }

}  // namespace

std::vector<Contour> stroke_path(const std::vector<Eigen::Vector2d>& in, bool closed, double width, LineCap cap,
                                 LineJoin join, double tolerance) {
  std::vector<Contour> out;
  const double hw = width / 2;
  if (!(hw > 0)) return out;
  // Consecutive repeated points carry no direction.
  std::vector<Eigen::Vector2d> p;
  for (const auto& q : in)
    if (p.empty() || (q - p.back()).norm() > 1e-12) p.push_back(q);
  if (closed && p.size() > 1 && (p.front() - p.back()).norm() <= 1e-12) p.pop_back();
  if (p.size() < 2) {
    if (!p.empty() && cap == LineCap::round) out.push_back(circle_contour(p[0], hw, tolerance));
    return out;
  }
  const std::size_t n = p.size(), segments = closed ? n : n - 1;
  for (std::size_t i = 0; i < segments; ++i) {
    Eigen::Vector2d a = p[i], b = p[(i + 1) % n];
    const Eigen::Vector2d d = (b - a).normalized(), m = hw * normal(d);
    if (!closed && cap == LineCap::square) {
      if (i == 0) a -= hw * d;
      if (i + 1 == segments) b += hw * d;
    }
    push_positive(out, {a + m, b + m, b - m, a - m});
  }
  // Joins at every vertex between two segments.
  for (std::size_t k = closed ? 0 : 1; k < (closed ? n : n - 1); ++k) {
    const Eigen::Vector2d& at = p[k];
    const Eigen::Vector2d d1 = (at - p[(k + n - 1) % n]).normalized(), d2 = (p[(k + 1) % n] - at).normalized();
    const double turn = d1.x() * d2.y() - d1.y() * d2.x();
    if (join == LineJoin::round) {
      out.push_back(circle_contour(at, hw, tolerance));
      continue;
    }
    if (std::abs(turn) < 1e-12 && d1.dot(d2) > 0) continue;  // straight on
    // The outer side is the one the path turns away from.
    const double side = turn > 0 ? -1.0 : 1.0;
    const Eigen::Vector2d n1 = normal(d1), n2 = normal(d2);
    const Eigen::Vector2d e1 = at + side * hw * n1, e2 = at + side * hw * n2;
    const double c = n1.dot(n2);
    if (join == LineJoin::miter && 1 + c > 1e-12) {
      const Eigen::Vector2d tip = at + side * hw * (n1 + n2) / (1 + c);
      if ((tip - at).norm() <= kMiterLimit * hw) {
        push_positive(out, {at, e1, tip, e2});
        continue;
      }
    }
    push_positive(out, {at, e1, e2});
  }
  if (!closed && cap == LineCap::round) {
    out.push_back(circle_contour(p.front(), hw, tolerance));
    out.push_back(circle_contour(p.back(), hw, tolerance));
  }
  return out;
}

std::vector<Contour> stroke_rect(const Eigen::Vector2d& corner, double w, double h, double width, LineJoin join, double tolerance) {
  std::vector<Contour> out;
  const double hw = width / 2;
  if (!(hw > 0) || !(w > 0) || !(h > 0)) return out;
  const Eigen::Vector2d lo = corner, hi = corner + Eigen::Vector2d(w, h);
  if (join == LineJoin::miter) {
    out.push_back({{lo.x() - hw, lo.y() - hw}, {hi.x() + hw, lo.y() - hw}, {hi.x() + hw, hi.y() + hw}, {lo.x() - hw, hi.y() + hw}});
  } else {  // the outer outline: the sides pushed out, the corners rounded or cut
    Contour c;
    const Eigen::Vector2d corners[4] = {{hi.x(), lo.y()}, hi, {lo.x(), hi.y()}, lo};
    const double start[4] = {-M_PI / 2, 0, M_PI / 2, M_PI};
    for (int k = 0; k < 4; ++k) {
      const int steps = join == LineJoin::round ? static_cast<int>(std::fmin(std::fmax(std::ceil((M_PI / 2) / std::acos(std::max(-1.0, 1.0 - tolerance / hw))), 2.0), 512.0)) : 1;
      for (int s = 0; s <= steps; ++s) {
        const double t = start[k] + (M_PI / 2) * s / steps;
        c.push_back(corners[k] + hw * Eigen::Vector2d(std::cos(t), std::sin(t)));
      }
    }
    out.push_back(std::move(c));
  }
  if (signed_area2(out[0]) < 0) std::reverse(out[0].begin(), out[0].end());
  if (w > width && h > width) {  // the hole, wound the other way
    Contour inner{{lo.x() + hw, lo.y() + hw}, {lo.x() + hw, hi.y() - hw}, {hi.x() - hw, hi.y() - hw}, {hi.x() - hw, lo.y() + hw}};
    if (signed_area2(inner) > 0) std::reverse(inner.begin(), inner.end());
    out.push_back(std::move(inner));
  }
  return out;
}

std::vector<Contour> stroke_circle(const Eigen::Vector2d& centre, double r, double width, double tolerance) {
  std::vector<Contour> out;
  if (!(width > 0)) return out;
  out.push_back(circle_contour(centre, r + width / 2, tolerance));
  if (r - width / 2 > 0) out.push_back(circle_contour(centre, r - width / 2, tolerance, true));
  return out;
}

}  // namespace eigenhand::render
