#include "lib/render/coverage_raster.hpp"

#include <algorithm>
#include <cmath>

namespace eigenhand::render {

CoveragePicture::CoveragePicture(int width, int height, int first_row)
    : width_(width), height_(height), first_row_(first_row), pixels_(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4, 0.0f) {}

// One edge's share of the coverage, in the box's cells (a and b relative to the box, which is w x h pixels).
// The box holds the whole region except where the picture's border cut it: an edge is clipped to the box's
// columns by moving what lies left of it onto its left side (it still covers every pixel to its right) and what
// lies right of it onto column w (it covers nothing inside).
void CoveragePicture::add_edge(Eigen::Vector2d a, Eigen::Vector2d b, int w, int h) {
  if (a.y() == b.y()) return;
  // Split at x = 0 and x = w, so that clamping the pieces keeps the part inside exact.
  for (const double cut : {0.0, static_cast<double>(w)}) {
    if ((a.x() < cut && b.x() > cut) || (a.x() > cut && b.x() < cut)) {
      const double t = (cut - a.x()) / (b.x() - a.x());
      const Eigen::Vector2d m(cut, a.y() + t * (b.y() - a.y()));
      add_edge(a, m, w, h);
      add_edge(m, b, w, h);
      return;
    }
  }
  a.x() = std::clamp(a.x(), 0.0, static_cast<double>(w));
  b.x() = std::clamp(b.x(), 0.0, static_cast<double>(w));
  double dir = 1.0;
  if (a.y() > b.y()) std::swap(a, b), dir = -1.0;
  const double ys = std::max(a.y(), 0.0), ye = std::min(b.y(), static_cast<double>(h));
  if (!(ys < ye)) return;
  const double dxdy = (b.x() - a.x()) / (b.y() - a.y());
  double x = std::clamp(a.x() + (ys - a.y()) * dxdy, 0.0, static_cast<double>(w));
  for (int row = static_cast<int>(std::floor(ys)); row < h && row < ye; ++row) {
    const double top = std::max(static_cast<double>(row), ys), bottom = std::min(row + 1.0, ye);
    const double dy = bottom - top;
    if (dy <= 0) continue;
    const double xn = std::clamp(x + dxdy * dy, 0.0, static_cast<double>(w));
    float* cell = &cells_[static_cast<std::size_t>(row) * static_cast<std::size_t>(cells_stride_)];
    const double d = dy * dir, xl = std::min(x, xn), xr = std::max(x, xn);
    const int il = static_cast<int>(std::floor(xl));
    if (xr <= il + 1.0) {  // inside one column: the pixel gets the part right of the edge's mean x
      const double mid = 0.5 * (x + xn) - il;
      cell[il] += static_cast<float>(d * (1.0 - mid));
      cell[il + 1] += static_cast<float>(d * mid);
    } else {
      // The area right of the edge inside column k, over the row's band: (dy / (xr - xl)) * g(k + 1), where
      // g(t) integrates clamp(t - x, 0, 1) over x in [xl, xr]. The cells hold its differences along the row.
      const double per_x = d / (xr - xl);
      const auto g = [&](double t) {
        const double full = std::clamp(t - 1.0 - xl, 0.0, xr - xl);
        const double lo = std::max(xl, t - 1.0), hi = std::min(xr, t);
        return full + (hi > lo ? 0.5 * ((t - lo) * (t - lo) - (t - hi) * (t - hi)) : 0.0);
      };
      const int ir = static_cast<int>(std::ceil(xr));
      double previous = 0.0;
      for (int k = il; k <= ir; ++k) {
        const double area = per_x * g(k + 1.0);
        cell[k] += static_cast<float>(area - previous);
        previous = area;
      }
    }
    x = xn;
  }
}

void CoveragePicture::fill(const std::vector<Contour>& contours, const Colour& colour) {
  double lx = INFINITY, ly = INFINITY, hx = -INFINITY, hy = -INFINITY;
  for (const auto& c : contours)
    for (const auto& p : c) lx = std::min(lx, p.x()), ly = std::min(ly, p.y()), hx = std::max(hx, p.x()), hy = std::max(hy, p.y());
  if (!(lx <= hx) || colour.a <= 0) return;
  // Clamped as doubles first: a coordinate far outside (or not finite) is no integer to convert.
  const auto clamp_to = [](double v, int lo, int hi) { return static_cast<int>(std::clamp(v, static_cast<double>(lo), static_cast<double>(hi))); };
  if (!std::isfinite(lx) || !std::isfinite(ly) || !std::isfinite(hx) || !std::isfinite(hy)) return;
  const int x0 = clamp_to(std::floor(lx), 0, width_), x1 = clamp_to(std::ceil(hx), 0, width_);
  const int y0 = clamp_to(std::floor(ly), first_row_, first_row_ + height_), y1 = clamp_to(std::ceil(hy), first_row_, first_row_ + height_);
  const int w = x1 - x0, h = y1 - y0;
  if (w <= 0 || h <= 0) return;
  // The cells are all zero between fills (each is cleared as it is read), so only a bigger box needs more.
  cells_stride_ = w + 2;
  const std::size_t need = static_cast<std::size_t>(cells_stride_) * static_cast<std::size_t>(h);
  if (cells_.size() < need) cells_.resize(need, 0.0f);
  const Eigen::Vector2d origin(x0, y0);
  for (const auto& c : contours)
    for (std::size_t i = 0; i < c.size(); ++i) add_edge(c[i] - origin, c[(i + 1) % c.size()] - origin, w, h);
  const float a = static_cast<float>(colour.a);
  const float pr = static_cast<float>(colour.r) * a, pg = static_cast<float>(colour.g) * a, pb = static_cast<float>(colour.b) * a;
  for (int row = 0; row < h; ++row) {
    float* cell = &cells_[static_cast<std::size_t>(row) * static_cast<std::size_t>(cells_stride_)];
    float* px = &pixels_[(static_cast<std::size_t>(y0 - first_row_ + row) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(x0)) * 4];
    float acc = 0.0f;
    cell[w] = cell[w + 1] = 0.0f;  // what lies right of the box
    for (int k = 0; k < w; ++k, px += 4) {
      acc += cell[k];
      cell[k] = 0.0f;
      const float cover = std::min(1.0f, std::abs(acc));
      if (cover < 1e-6f) continue;
      if (cover >= 1.0f && a >= 1.0f) {  // covered by an opaque colour: what was there goes
        px[0] = pr, px[1] = pg, px[2] = pb, px[3] = 1.0f;
        continue;
      }
      const float keep = 1.0f - cover * a;
      px[0] = pr * cover + px[0] * keep;
      px[1] = pg * cover + px[1] * keep;
      px[2] = pb * cover + px[2] * keep;
      px[3] = a * cover + px[3] * keep;
    }
  }
}

std::vector<std::uint8_t> CoveragePicture::rgba() const {
  std::vector<std::uint8_t> out(pixels_.size());
  // Rounded to the nearest of 0..255 (the values are within 0..1 up to float rounding, clamped).
  const auto byte = [](float v) { return static_cast<std::uint8_t>(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f); };
  bool opaque = true;
  for (std::size_t i = 3; i < pixels_.size(); i += 4) opaque &= pixels_[i] >= 1.0f;
  if (opaque) {  // premultiplied is plain: one loop over every value
    for (std::size_t i = 0; i < pixels_.size(); ++i) out[i] = byte(pixels_[i]);
    return out;
  }
  for (std::size_t i = 0; i < pixels_.size(); i += 4) {
    const float a = pixels_[i + 3];
    const float inv = a > 0.0f ? 1.0f / a : 0.0f;
    for (std::size_t c = 0; c < 3; ++c) out[i + c] = byte(pixels_[i + c] * inv);
    out[i + 3] = byte(a);
  }
  return out;
}

Contour circle_contour(const Eigen::Vector2d& centre, double radius, double tolerance, bool reverse) {
  const double r = std::max(radius, 0.0);
  int n = 8;
  if (r > tolerance) n = static_cast<int>(std::fmin(std::fmax(std::ceil(M_PI / std::acos(1.0 - tolerance / r)), 8.0), 2048.0));  // (fmax: a NaN gives 8)
  Contour c(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    const double t = 2.0 * M_PI * (reverse ? n - k : k) / n;
    c[static_cast<std::size_t>(k)] = centre + r * Eigen::Vector2d(std::cos(t), std::sin(t));
  }
  return c;
}

double signed_area2(const Contour& c) {
  double s = 0.0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    const auto& p = c[i];
    const auto& q = c[(i + 1) % c.size()];
    s += p.x() * q.y() - q.x() * p.y();
  }
  return s;
}

}  // namespace eigenhand::render
