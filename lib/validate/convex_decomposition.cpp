#include "lib/validate/convex_decomposition.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <numeric>
#include <stdexcept>
#include <tuple>

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

namespace eigenhand::validate {

bool DecompositionSettings::IsValid(std::string* why) const {
  auto fail = [&](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (max_pieces_per_shell < 1) return fail("max_pieces_per_shell must be >= 1");
  if (!(concavity_tolerance >= 0)) return fail("concavity_tolerance must be >= 0");
  if (!(min_piece_size > 0)) return fail("min_piece_size must be > 0");
  if (!(ray_pitch > 0)) return fail("ray_pitch must be > 0");
  return true;
}

int shell_of_triangles(const geometry::Mesh& mesh, std::vector<int>& shell) {
  const int nv = mesh.vertex_count(), nt = mesh.triangle_count();
  std::vector<int> parent(static_cast<std::size_t>(nv));
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int a) {
    while (parent[static_cast<std::size_t>(a)] != a) {
      parent[static_cast<std::size_t>(a)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(a)])];
      a = parent[static_cast<std::size_t>(a)];
    }
    return a;
  };
  for (int t = 0; t < nt; ++t)
    for (int k = 1; k < 3; ++k) {
      const int a = find(mesh.triangles(t, 0)), b = find(mesh.triangles(t, k));
      if (a != b) parent[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
    }
  // Shells numbered by their first triangle.
  std::map<int, int> id;
  shell.assign(static_cast<std::size_t>(nt), 0);
  for (int t = 0; t < nt; ++t) {
    const int root = find(mesh.triangles(t, 0));
    auto it = id.find(root);
    if (it == id.end()) it = id.emplace(root, static_cast<int>(id.size())).first;
    shell[static_cast<std::size_t>(t)] = it->second;
  }
  return static_cast<int>(id.size());
}

namespace {

// Second moments accumulated as integrals of 1, x, x x' over the solid.
struct Moments {
  double v = 0;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
  MassProperties finish() const {
    MassProperties m;
    m.volume = v;
    if (!(v > 0)) return m;
    m.centroid = first / v;
    const Eigen::Matrix3d C = second - v * m.centroid * m.centroid.transpose();
    m.inertia = C.trace() * Eigen::Matrix3d::Identity() - C;
    return m;
  }
};

}  // namespace

MassProperties mesh_mass_properties(const geometry::Mesh& mesh) {
  Moments mo;
  for (int t = 0; t < mesh.triangle_count(); ++t) {
    const Eigen::Vector3d a = mesh.vertices.row(mesh.triangles(t, 0)).transpose();
    const Eigen::Vector3d b = mesh.vertices.row(mesh.triangles(t, 1)).transpose();
    const Eigen::Vector3d c = mesh.vertices.row(mesh.triangles(t, 2)).transpose();
    const double v = a.dot(b.cross(c)) / 6.0;  // tetrahedron (0, a, b, c)
    const Eigen::Vector3d s = a + b + c;
    mo.v += v;
    mo.first += v * s / 4.0;
    mo.second += v / 20.0 * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
  }
  return mo.finish();
}

namespace {

// Volume, vertices and faces of the hull Qhull has built. Qhull reports
// errors here through longjmp (NOerrexit off, as in lib/quality/gws.cpp);
// only C frames are skipped and nothing here needs a destructor before the
// jump: the outputs are written through pointers after the last Qhull call.
int measure_hull(qhT* qh, const Eigen::MatrixX3d& points, double* volume, std::vector<int>* ids,
                 std::vector<Eigen::Vector3i>* tris, std::vector<Eigen::Vector3d>* normals) {
  const int code = setjmp(qh->errexit);
  if (code == 0) {
    qh->NOerrexit = False;
    qh_getarea(qh, qh->facet_list);
    *volume = qh->totvol;
    vertexT* vertex;
    FORALLvertices ids->push_back(qh_pointid(qh, vertex->point));
    facetT* facet;
    FORALLfacets {
      int idx[3], n = 0;
      vertexT** vertexp;
      FOREACHvertex_(facet->vertices) if (n < 3) idx[n++] = qh_pointid(qh, vertex->point);
      if (n != 3) continue;
      tris->emplace_back(idx[0], idx[1], idx[2]);
      normals->emplace_back(facet->normal[0], facet->normal[1], facet->normal[2]);
    }
  }
  qh->NOerrexit = True;
  (void)points;
  return code;
}

}  // namespace

double hull_volume(const Eigen::MatrixX3d& points, Eigen::MatrixX3d* hull_vertices, Eigen::MatrixX3i* hull_triangles) {
  if (hull_vertices) hull_vertices->resize(0, 3);
  if (hull_triangles) hull_triangles->resize(0, 3);
  if (points.rows() < 4) return 0.0;
  std::vector<coordT> pts(static_cast<std::size_t>(3 * points.rows()));
  for (Eigen::Index i = 0; i < points.rows(); ++i)
    for (int k = 0; k < 3; ++k) pts[static_cast<std::size_t>(3 * i + k)] = points(i, k);
  char* buf = nullptr;
  std::size_t len = 0;
  FILE* err = open_memstream(&buf, &len);
  if (!err) return 0.0;
  auto holder = std::make_unique<qhT>();
  qhT* qh = holder.get();
  qh_zero(qh, err);
  char cmd[] = "qhull Qt";
  double volume = 0.0;
  std::vector<int> ids;
  std::vector<Eigen::Vector3i> tris;
  std::vector<Eigen::Vector3d> normals;
  int code = qh_new_qhull(qh, 3, static_cast<int>(points.rows()), pts.data(), False, cmd, nullptr, err);
  if (code == qh_ERRnone) code = measure_hull(qh, points, &volume, &ids, &tris, &normals);
  qh_freeqhull(qh, !qh_ALL);
  int curlong = 0, totlong = 0;
  qh_memfreeshort(qh, &curlong, &totlong);
  std::fclose(err);
  std::free(buf);
  if (code != qh_ERRnone) return 0.0;
  std::sort(ids.begin(), ids.end());
  auto index = [&](int id) { return static_cast<int>(std::lower_bound(ids.begin(), ids.end(), id) - ids.begin()); };
  if (hull_vertices) {
    hull_vertices->resize(static_cast<Eigen::Index>(ids.size()), 3);
    for (std::size_t k = 0; k < ids.size(); ++k) hull_vertices->row(static_cast<Eigen::Index>(k)) = points.row(ids[k]);
  }
  if (hull_triangles) {
    // With Qt every facet is a triangle; wind each counter-clockwise seen
    // from outside (along its outward normal).
    hull_triangles->resize(static_cast<Eigen::Index>(tris.size()), 3);
    for (std::size_t k = 0; k < tris.size(); ++k) {
      Eigen::Vector3i t = tris[k];
      const Eigen::Vector3d a = points.row(t[0]).transpose(), b = points.row(t[1]).transpose(),
                            c = points.row(t[2]).transpose();
      if ((b - a).cross(c - a).dot(normals[k]) < 0) std::swap(t[1], t[2]);
      hull_triangles->row(static_cast<Eigen::Index>(k)) << index(t[0]), index(t[1]), index(t[2]);
    }
  }
  return std::max(0.0, volume);
}

namespace {

struct Crossing {
  double z;
  int sign;  // +1 entering the shell going up (+z), -1 leaving
  int shell;
};

using Interval = std::pair<double, double>;

// Inside intervals of a sorted list of crossings by depth counting.
std::vector<Interval> intervals(const std::vector<Crossing>& cs) {
  std::vector<Interval> out;
  int depth = 0;
  double start = 0;
  for (const Crossing& c : cs) {
    const int before = depth;
    depth += c.sign;
    if (before <= 0 && depth > 0) start = c.z;
    if (before > 0 && depth <= 0) out.emplace_back(start, c.z);
  }
  return out;
}

struct Box {
  int ix0, ix1, iy0, iy1;
  double z0, z1;
};

struct Piece {
  Box box;
  double hull = 0, solid = 0;
  Eigen::MatrixX3d vertices;
  Eigen::MatrixX3i triangles;
  bool final = false;
  double concavity() const { return std::max(0.0, hull - solid); }
};

class Decomposer {
 public:
  Decomposer(const geometry::Mesh& mesh, const DecompositionSettings& s) : mesh_(mesh), s_(s) {
    shells_ = shell_of_triangles(mesh, shell_);
    tris_.resize(static_cast<std::size_t>(shells_));
    for (int t = 0; t < mesh.triangle_count(); ++t) tris_[static_cast<std::size_t>(shell_[static_cast<std::size_t>(t)])].push_back(t);
    lo_ = mesh.vertices.colwise().minCoeff().transpose();
    hi_ = mesh.vertices.colwise().maxCoeff().transpose();
    h_ = s.ray_pitch;
    nx_ = std::max(1, static_cast<int>(std::ceil((hi_.x() - lo_.x()) / h_)));
    ny_ = std::max(1, static_cast<int>(std::ceil((hi_.y() - lo_.y()) / h_)));
    cast_rays();
  }

  int shells() const { return shells_; }
  double x_of(int i) const { return lo_.x() + i * h_; }
  double y_of(int j) const { return lo_.y() + j * h_; }

  Moments union_moments() const {
    Moments mo;
    const double a = h_ * h_;
    for (int j = 0; j < ny_; ++j)
      for (int i = 0; i < nx_; ++i) {
        const auto& all = cells_[static_cast<std::size_t>(i + nx_ * j)];
        if (all.empty()) continue;
        const double x = sample_x(i), y = sample_y(j);
        for (const Interval& iv : intervals(all)) {
          const double za = iv.first, zb = iv.second, L = zb - za;
          const double z1 = (zb * zb - za * za) / 2, z2 = (zb * zb * zb - za * za * za) / 3;
          mo.v += a * L;
          mo.first += a * Eigen::Vector3d(x * L, y * L, z1);
          Eigen::Matrix3d S;
          S << x * x * L + h_ * h_ / 12 * L, x * y * L, x * z1,  //
              x * y * L, y * y * L + h_ * h_ / 12 * L, y * z1,   //
              x * z1, y * z1, z2;
          mo.second += a * S;
        }
      }
    return mo;
  }

  double shell_volume(int s) const {
    return solid_volume(s, Box{0, nx_, 0, ny_, lo_.z() - 1.0, hi_.z() + 1.0});
  }

  std::vector<Piece> decompose_shell(int s) {
    const double volume = shell_volume(s);
    Eigen::Vector3d slo = Eigen::Vector3d::Constant(1e300), shi = -slo;
    for (int t : tris_[static_cast<std::size_t>(s)])
      for (int k = 0; k < 3; ++k) {
        slo = slo.cwiseMin(mesh_.vertices.row(mesh_.triangles(t, k)).transpose());
        shi = shi.cwiseMax(mesh_.vertices.row(mesh_.triangles(t, k)).transpose());
      }
    Box b{std::clamp(static_cast<int>(std::floor((slo.x() - lo_.x()) / h_)), 0, nx_ - 1),
          std::clamp(static_cast<int>(std::ceil((shi.x() - lo_.x()) / h_)), 1, nx_),
          std::clamp(static_cast<int>(std::floor((slo.y() - lo_.y()) / h_)), 0, ny_ - 1),
          std::clamp(static_cast<int>(std::ceil((shi.y() - lo_.y()) / h_)), 1, ny_),
          slo.z(), shi.z()};
    std::vector<Piece> pieces{evaluate(s, b)};
    const double tol = s_.concavity_tolerance * volume;
    while (static_cast<int>(pieces.size()) < s_.max_pieces_per_shell) {
      int worst = -1;
      for (std::size_t k = 0; k < pieces.size(); ++k)
        if (!pieces[k].final && pieces[k].concavity() > tol &&
            (worst < 0 || pieces[k].concavity() > pieces[static_cast<std::size_t>(worst)].concavity()))
          worst = static_cast<int>(k);
      if (worst < 0) break;
      Piece& p = pieces[static_cast<std::size_t>(worst)];
      bool found = false;
      Piece best_a, best_b;
      double best = 0;
      for (const auto& [a, c] : splits(p.box)) {
        Piece pa = evaluate(s, a), pc = evaluate(s, c);
        const double total = pa.concavity() + pc.concavity();
        if (!found || total < best) {
          found = true;
          best = total;
          best_a = std::move(pa);
          best_b = std::move(pc);
        }
      }
      if (!found) {
        p.final = true;
        continue;
      }
      std::vector<Piece> next;
      for (std::size_t k = 0; k < pieces.size(); ++k) {
        if (static_cast<int>(k) != worst) {
          next.push_back(std::move(pieces[k]));
          continue;
        }
        for (Piece* q : {&best_a, &best_b})
          if (q->hull > 0) next.push_back(std::move(*q));
      }
      pieces = std::move(next);
    }
    std::vector<Piece> out;
    for (auto& p : pieces)
      if (p.hull > 0) out.push_back(std::move(p));
    return out;
  }

 private:
  double sample_x(int i) const { return lo_.x() + (i + 0.5137) * h_; }  // off-centre: no ray meets a grid-aligned edge
  double sample_y(int j) const { return lo_.y() + (j + 0.4871) * h_; }

  void cast_rays() {
    cells_.assign(static_cast<std::size_t>(nx_ * ny_), {});
    for (int t = 0; t < mesh_.triangle_count(); ++t) {
      const Eigen::Vector3d a = mesh_.vertices.row(mesh_.triangles(t, 0)).transpose();
      const Eigen::Vector3d b = mesh_.vertices.row(mesh_.triangles(t, 1)).transpose();
      const Eigen::Vector3d c = mesh_.vertices.row(mesh_.triangles(t, 2)).transpose();
      const double nz = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();  // 2 x projected signed area
      if (nz == 0) continue;
      const int i0 = std::max(0, static_cast<int>(std::floor((std::min({a.x(), b.x(), c.x()}) - lo_.x()) / h_)) - 1);
      const int i1 = std::min(nx_ - 1, static_cast<int>(std::floor((std::max({a.x(), b.x(), c.x()}) - lo_.x()) / h_)) + 1);
      const int j0 = std::max(0, static_cast<int>(std::floor((std::min({a.y(), b.y(), c.y()}) - lo_.y()) / h_)) - 1);
      const int j1 = std::min(ny_ - 1, static_cast<int>(std::floor((std::max({a.y(), b.y(), c.y()}) - lo_.y()) / h_)) + 1);
      for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i) {
          const double x = sample_x(i), y = sample_y(j);
          // Barycentric coordinates in the x-y projection.
          const double wa = ((b.x() - x) * (c.y() - y) - (b.y() - y) * (c.x() - x)) / nz;
          const double wb = ((c.x() - x) * (a.y() - y) - (c.y() - y) * (a.x() - x)) / nz;
          const double wc = 1.0 - wa - wb;
          if (wa < 0 || wb < 0 || wc < 0) continue;
          const double z = wa * a.z() + wb * b.z() + wc * c.z();
          cells_[static_cast<std::size_t>(i + nx_ * j)].push_back({z, nz > 0 ? -1 : +1, shell_[static_cast<std::size_t>(t)]});
        }
    }
    shell_intervals_.assign(static_cast<std::size_t>(shells_), std::vector<std::vector<Interval>>(cells_.size()));
    for (std::size_t k = 0; k < cells_.size(); ++k) {
      auto& cs = cells_[k];
      std::sort(cs.begin(), cs.end(), [](const Crossing& p, const Crossing& q) {
        return p.z != q.z ? p.z < q.z : p.sign > q.sign;  // enter before leave at equal heights
      });
      std::vector<std::vector<Crossing>> per(static_cast<std::size_t>(shells_));
      for (const Crossing& c : cs) per[static_cast<std::size_t>(c.shell)].push_back(c);
      for (int s = 0; s < shells_; ++s) shell_intervals_[static_cast<std::size_t>(s)][k] = intervals(per[static_cast<std::size_t>(s)]);
    }
  }

  double solid_volume(int s, const Box& b) const {
    double v = 0;
    const auto& iv = shell_intervals_[static_cast<std::size_t>(s)];
    for (int j = b.iy0; j < b.iy1; ++j)
      for (int i = b.ix0; i < b.ix1; ++i)
        for (const Interval& in : iv[static_cast<std::size_t>(i + nx_ * j)])
          v += std::max(0.0, std::min(in.second, b.z1) - std::max(in.first, b.z0));
    return v * h_ * h_;
  }

  // Generalized winding number of the shell about p (1 inside, 0 outside).
  bool inside(int s, const Eigen::Vector3d& p) {
    const auto key = std::make_tuple(s, p.x(), p.y(), p.z());
    if (auto it = inside_cache_.find(key); it != inside_cache_.end()) return it->second;
    double w = 0;
    for (int t : tris_[static_cast<std::size_t>(s)]) {
      const Eigen::Vector3d a = mesh_.vertices.row(mesh_.triangles(t, 0)).transpose() - p;
      const Eigen::Vector3d b = mesh_.vertices.row(mesh_.triangles(t, 1)).transpose() - p;
      const Eigen::Vector3d c = mesh_.vertices.row(mesh_.triangles(t, 2)).transpose() - p;
      const double la = a.norm(), lb = b.norm(), lc = c.norm();
      const double num = a.dot(b.cross(c));
      const double den = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
      w += 2.0 * std::atan2(num, den);
    }
    const bool in = w / (4.0 * M_PI) > 0.5;
    inside_cache_.emplace(key, in);
    return in;
  }

  Piece evaluate(int s, const Box& b) {
    Piece p;
    p.box = b;
    const Eigen::Vector3d blo(x_of(b.ix0), y_of(b.iy0), b.z0), bhi(x_of(b.ix1), y_of(b.iy1), b.z1);
    std::vector<Eigen::Vector3d> pts;
    std::vector<Eigen::Vector3d> poly, next;
    for (int t : tris_[static_cast<std::size_t>(s)]) {
      poly.clear();
      bool outside = false;
      for (int k = 0; k < 3; ++k) poly.push_back(mesh_.vertices.row(mesh_.triangles(t, k)).transpose());
      for (int axis = 0; axis < 3 && !outside; ++axis) {
        double mn = poly[0][axis], mx = mn;
        for (const auto& v : poly) mn = std::min(mn, v[axis]), mx = std::max(mx, v[axis]);
        if (mx < blo[axis] || mn > bhi[axis]) outside = true;
      }
      if (outside) continue;
      // Sutherland-Hodgman against the six faces of the box.
      for (int face = 0; face < 6 && !poly.empty(); ++face) {
        const int axis = face / 2;
        const bool upper = face % 2;
        const double bound = upper ? bhi[axis] : blo[axis];
        auto in = [&](const Eigen::Vector3d& v) { return upper ? v[axis] <= bound : v[axis] >= bound; };
        next.clear();
        for (std::size_t k = 0; k < poly.size(); ++k) {
          const Eigen::Vector3d& u = poly[k];
          const Eigen::Vector3d& v = poly[(k + 1) % poly.size()];
          const bool iu = in(u), iv = in(v);
          if (iu) next.push_back(u);
          if (iu != iv) {
            const double f = (bound - u[axis]) / (v[axis] - u[axis]);
            Eigen::Vector3d w = u + f * (v - u);
            w[axis] = bound;
            next.push_back(w);
          }
        }
        poly.swap(next);
      }
      pts.insert(pts.end(), poly.begin(), poly.end());
    }
    if (pts.empty()) return p;  // the box holds nothing of the shell
    for (int c = 0; c < 8; ++c) {
      const Eigen::Vector3d corner(c & 1 ? bhi.x() : blo.x(), c & 2 ? bhi.y() : blo.y(), c & 4 ? bhi.z() : blo.z());
      if (inside(s, corner)) pts.push_back(corner);
    }
    std::sort(pts.begin(), pts.end(), [](const Eigen::Vector3d& u, const Eigen::Vector3d& v) {
      return std::lexicographical_compare(u.data(), u.data() + 3, v.data(), v.data() + 3);
    });
    pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
    Eigen::MatrixX3d P(static_cast<Eigen::Index>(pts.size()), 3);
    for (std::size_t k = 0; k < pts.size(); ++k) P.row(static_cast<Eigen::Index>(k)) = pts[k].transpose();
    p.hull = hull_volume(P, &p.vertices, &p.triangles);
    p.solid = solid_volume(s, b);
    return p;
  }

  std::vector<std::pair<Box, Box>> splits(const Box& b) const {
    std::vector<std::pair<Box, Box>> out;
    const int min_cells = static_cast<int>(std::ceil(s_.min_piece_size / h_));
    for (int axis = 0; axis < 3; ++axis) {
      std::vector<int> used;
      for (int k = 1; k <= 5; ++k) {
        Box a = b, c = b;
        if (axis < 2) {
          const int i0 = axis == 0 ? b.ix0 : b.iy0, i1 = axis == 0 ? b.ix1 : b.iy1;
          const int cut = i0 + static_cast<int>(std::lround(k * (i1 - i0) / 6.0));
          if (cut - i0 < min_cells || i1 - cut < min_cells) continue;
          if (std::find(used.begin(), used.end(), cut) != used.end()) continue;
          used.push_back(cut);
          (axis == 0 ? a.ix1 : a.iy1) = cut;
          (axis == 0 ? c.ix0 : c.iy0) = cut;
        } else {
          if (b.z1 - b.z0 < 2 * s_.min_piece_size) continue;
          const double cut = b.z0 + k * (b.z1 - b.z0) / 6.0;
          if (cut - b.z0 < s_.min_piece_size || b.z1 - cut < s_.min_piece_size) continue;
          a.z1 = cut;
          c.z0 = cut;
        }
        out.emplace_back(a, c);
      }
    }
    return out;
  }

  const geometry::Mesh& mesh_;
  const DecompositionSettings& s_;
  std::vector<int> shell_;
  int shells_ = 0;
  std::vector<std::vector<int>> tris_;
  Eigen::Vector3d lo_, hi_;
  double h_ = 0;
  int nx_ = 0, ny_ = 0;
  std::vector<std::vector<Crossing>> cells_;
  std::vector<std::vector<std::vector<Interval>>> shell_intervals_;  // [shell][cell]
  std::map<std::tuple<int, double, double, double>, bool> inside_cache_;
};

}  // namespace

Decomposition decompose(const geometry::Mesh& mesh, const DecompositionSettings& s) {
  std::string why;
  if (!s.IsValid(&why)) throw std::invalid_argument("convex decomposition: " + why);
  if (mesh.triangle_count() == 0) throw std::invalid_argument("convex decomposition: the mesh has no triangles");
  Decomposer d(mesh, s);
  Decomposition out;
  out.shells = d.shells();
  out.mass = out.shells == 1 ? mesh_mass_properties(mesh) : d.union_moments().finish();
  double excess = 0;
  for (int k = 0; k < out.shells; ++k) {
    out.shell_volumes.push_back(d.shell_volume(k));
    for (Piece& p : d.decompose_shell(k)) {
      excess += p.concavity();
      out.pieces.push_back({k, std::move(p.vertices), std::move(p.triangles), p.hull, p.solid});
    }
  }
  out.excess = out.mass.volume > 0 ? excess / out.mass.volume : 0.0;
  return out;
}

}  // namespace eigenhand::validate
