#include "lib/quality/gws.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <memory>

#include "lib/contact/wrench_samples.hpp"
#include "lib/io/number_format.hpp"

// Qhull's C headers define macros (True, False, minimize_, ...): keep them
// after every C++ header and out of gws.hpp.
extern "C" {
#include <libqhull_r/qhull_ra.h>
}

namespace eigenhand::quality {

const char* to_string(GwsStatus s) {
  switch (s) {
    case GwsStatus::ok: return "ok";
    case GwsStatus::not_form_closed: return "not_form_closed";
    case GwsStatus::degenerate: return "degenerate";
    case GwsStatus::error: return "error";
  }
  return "error";
}

Eigen::MatrixXd gws_wrenches(const std::vector<GwsContact>& contacts, const Eigen::Vector3d& object_origin,
                             int friction_edges, double rho) {
  std::vector<Eigen::MatrixXd> gens;
  Eigen::Index cols = 0;
  for (const GwsContact& c : contacts) {
    gens.push_back(contact::unit_normal_generators(c.model, c.normal, c.friction, c.torsion, friction_edges));
    cols += gens.back().cols();
  }
  Eigen::MatrixXd w(6, cols);
  Eigen::Index j0 = 0;
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    const Eigen::MatrixXd& g = gens[i];
    for (Eigen::Index j = 0; j < g.cols(); ++j)
      w.col(j0 + j) = blocks::object_wrench(contacts[i].point, contacts[i].normal, object_origin, g.col(j).head<3>(),
                                           g.rows() == 4 ? g(3, j) : 0.0);
    j0 += g.cols();
  }
  if (w.cols() > 0) w.bottomRows(3) /= rho;  // no contacts: a block of an empty matrix offsets a null pointer (UB)
  return w;
}

Eigen::MatrixXd gws_wrenches(const blocks::GraspBlocks& b, double rho) {
  Eigen::MatrixXd w = b.G;
  if (w.cols() > 0) w.bottomRows(3) /= rho;  // no contacts: a block of an empty matrix offsets a null pointer (UB)
  return w;
}

double gws_length_scale(const model::HandModel& m, const pool::Grasp& g) { return g.object_radius.value_or(m.length_scale); }

namespace {

double coordinate_scale(const Eigen::MatrixXd& w) { return w.size() ? w.cwiseAbs().maxCoeff() : 0.0; }

// gws_epsilon: a point counts as beyond a facet by more than this times the
// coordinate scale (plus the facet's width); at most this many rounds of a
// growing subset, each adding the farthest point beyond each of its this
// many nearest facets, before the whole hull is taken instead. With the hull
// kept between rounds (IncrementalHull), one point per round is cheapest:
// every point added costs in proportion to the facets it sees, and a point
// found for the second to fourth nearest facets is often not needed once
// the nearest has moved. On the stable grasps of `bench candidates -n 100`
// (and those of -n 20 counted in instructions), 1 facet per round against 4
// (from the coordinate axes' first subset): 13 rounds instead of 7, hulls of
// 403 facets instead of 468 on average, the epsilon 12.6% fewer
// instructions, stable grasps 10% less time; the same epsilon to 6e-15
// relative (the last facet's plane from other vertices of the same face).
// 2 per round cost 6% more than 1 from the principal axes' first subset.
// (Measured before, with the hull built anew each round: 32 facets per
// round 6% more than 4, 64 9% more.)
constexpr double kSupportTolerance = 1e-12;
constexpr int kEpsilonRounds = 128;
constexpr std::size_t kEpsilonFacetsPerRound = 1;

// A hull facet's plane: unit outward normal, and the origin's signed
// distance inside it (Qhull's -offset).
struct FacetPlane {
  Eigen::Matrix<double, 6, 1> normal;
  double distance;
};

// Epsilon, volume, facets and width of the hull Qhull just built. qh_getarea
// may stop on an error like any Qhull call: with NOerrexit set (as
// qh_new_qhull leaves it) that would exit() the process, so errors come back
// here through setjmp, as in Qhull's own user_eg_r.c. Only C frames are
// skipped and nothing here needs a destructor.
int measure_hull(qhT* q, bool volume, GwsQuality& r, std::vector<FacetPlane>* planes) {
  const int code = setjmp(q->errexit);
  if (code == 0) {
    q->NOerrexit = False;
    if (volume) qh_getarea(q, q->facet_list);  // sets totvol (and totarea)
    double eps = std::numeric_limits<double>::infinity();
    int facets = 0;
    // Facet planes are normal . x + offset = 0 with unit outward normals, so
    // the origin's signed distance inside the facet is -offset.
    for (facetT* facet = q->facet_list; facet && facet->next; facet = facet->next) {
      eps = std::min(eps, -facet->offset);
      ++facets;
      if (planes) planes->push_back({Eigen::Map<const Eigen::Matrix<double, 6, 1>>(facet->normal), -facet->offset});
    }
    r.epsilon = eps;
    r.volume = volume ? q->totvol : 0.0;
    r.facets = facets;
    // How far points stick out of, and vertices sink below, their facets:
    // what a facet plane, hence epsilon, may be off by. With joggling, the
    // planes are exact for the moved points, which moved by up to JOGGLEmax.
    r.width = std::max({q->max_outside, q->max_vertex, -q->min_vertex, q->JOGGLEmax < REALmax / 2 ? q->JOGGLEmax : 0.0});
  }
  q->NOerrexit = True;
  return code;
}

// Runs Qhull once on the points with the given options; fills r (epsilon,
// volume, facets) on success and returns Qhull's exit code (qh_ERRnone = 0),
// with everything Qhull printed in *log.
int run_qhull(const Eigen::MatrixXd& w, const char* options, bool volume, GwsQuality& r, std::string* log,
              std::vector<FacetPlane>* planes = nullptr) {
  // Qhull reads point j at points + 6 j: the column-major 6 x N matrix as it is.
  // It wants a mutable array (and a mutable command string) but, with
  // ismalloc = False, neither changes nor frees them.
  std::vector<coordT> points(w.data(), w.data() + w.size());
  std::string cmd = options;
  // Qhull reports on a FILE*: capture it, so that a failure is a message
  // in our result rather than text on the user's stderr.
  char* buf = nullptr;
  std::size_t len = 0;
  FILE* err = open_memstream(&buf, &len);
  if (!err) {
    *log = "cannot open a memory stream for Qhull's messages";
    return qh_ERRmem;
  }
  // One qhT per call (it is large: on the heap): libqhull_r keeps no global
  // state, so concurrent calls on different threads are safe.
  auto qh = std::make_unique<qhT>();
  qh_zero(qh.get(), err);
  // qh_new_qhull catches its own errors with setjmp/longjmp inside C code
  // only (no C++ frame is skipped) and returns the exit code.
  const int code = qh_new_qhull(qh.get(), 6, static_cast<int>(w.cols()), points.data(), False, cmd.data(), nullptr, err);
  const int measured = code == qh_ERRnone ? measure_hull(qh.get(), volume, r, planes) : code;
  qh_freeqhull(qh.get(), !qh_ALL);
  int curlong = 0, totlong = 0;
  qh_memfreeshort(qh.get(), &curlong, &totlong);
  std::fclose(err);
  *log = buf ? std::string(buf, len) : std::string();
  std::free(buf);
  return measured;
}

std::string short_number(double v) { return io::format_significant(v, 2); }

// First line of Qhull's report, for a one-line message.
std::string first_line(const std::string& text) {
  const auto start = text.find_first_not_of("\n ");
  if (start == std::string::npos) return "no message";
  return text.substr(start, text.find('\n', start) - start);
}

// The hull of a growing subset of the columns of w, kept by Qhull between
// additions (qh_addpoint, as in Qhull's user_eg2_r.c): adding the few points
// a round of gws_epsilon finds costs a fraction of building the larger hull
// again. Qhull holds pointers into `coords_` (all of w, which never moves)
// and reports on a memory stream. Errors inside Qhull come back through
// setjmp (see measure_hull); after one, the hull is not used again.
class IncrementalHull {
 public:
  explicit IncrementalHull(const Eigen::MatrixXd& w) : coords_(w.data(), w.data() + w.size()), qh_(new qhT) {
    err_ = open_memstream(&buf_, &len_);
  }
  ~IncrementalHull() {
    if (started_) {
      qh_freeqhull(qh_.get(), !qh_ALL);
      int curlong = 0, totlong = 0;
      qh_memfreeshort(qh_.get(), &curlong, &totlong);
    }
    if (err_) std::fclose(err_);
    std::free(buf_);
  }
  IncrementalHull(const IncrementalHull&) = delete;
  IncrementalHull& operator=(const IncrementalHull&) = delete;

  // The hull of these columns (at least 7, spanning R^6), options "Qx" as
  // for the whole hull. Qhull exit code.
  int build(const std::vector<Eigen::Index>& subset) {
    if (!err_) return qh_ERRmem;
    first_.clear();
    for (const Eigen::Index j : subset) first_.insert(first_.end(), point(j), point(j) + 6);
    char cmd[] = "qhull Qx";
    qh_zero(qh_.get(), err_);
    started_ = true;
    return qh_new_qhull(qh_.get(), 6, static_cast<int>(subset.size()), first_.data(), False, cmd, nullptr, err_);
  }
  // Adds column j when it lies outside the current hull (*added says).
  int add(Eigen::Index j, bool* added) {
    qhT* q = qh_.get();
    *added = false;
    const int code = setjmp(q->errexit);
    if (code == 0) {
      q->NOerrexit = False;
      boolT outside = False;
      realT dist = 0;
      facetT* facet = qh_findbestfacet(q, point(j), !qh_ALL, &dist, &outside);
      if (outside) {
        qh_setappend(q, &q->other_points, point(j));  // so that qh_pointid knows it
        qh_addpoint(q, point(j), facet, False);
        *added = true;
      }
    }
    q->NOerrexit = True;
    return code;
  }
  int measure(GwsQuality& r, std::vector<FacetPlane>& planes) {
    planes.clear();
    return measure_hull(qh_.get(), false, r, &planes);
  }

 private:
  coordT* point(Eigen::Index j) { return coords_.data() + 6 * j; }
  std::vector<coordT> coords_, first_;
  std::unique_ptr<qhT> qh_;
  bool started_ = false;
  char* buf_ = nullptr;
  std::size_t len_ = 0;
  FILE* err_ = nullptr;
};

}  // namespace

int affine_rank(const Eigen::MatrixXd& points, double rel_tol) {
  if (points.cols() < 2) return 0;
  const Eigen::MatrixXd centred = points.colwise() - points.rowwise().mean();
  const Eigen::VectorXd s = Eigen::JacobiSVD<Eigen::MatrixXd>(centred).singularValues();
  const double tol = rel_tol * std::max(s.size() ? s[0] : 0.0, coordinate_scale(points));
  int rank = 0;
  for (Eigen::Index i = 0; i < s.size(); ++i) rank += s[i] > tol;
  return rank;
}

namespace {

// The checks before any hull: false (with r set) for bad input.
bool valid_points(const Eigen::MatrixXd& w, GwsQuality& r) {
  r.points = static_cast<int>(w.cols());
  if (w.rows() != 6) {
    r.message = "wrench points must have 6 rows, got " + std::to_string(w.rows());
    return false;
  }
  if (!w.allFinite()) {
    r.message = "wrench points hold NaN or Inf";
    return false;
  }
  return true;
}

}  // namespace

GwsQuality gws_epsilon(const Eigen::MatrixXd& w) {
  GwsQuality r;
  if (!valid_points(w, r) || w.cols() < 7) return gws_quality(w, /*volume=*/false);
  const double scale = coordinate_scale(w), tol = kSupportTolerance * scale;
  // The first subset: the points extreme along both ways of the cloud's 6
  // principal axes (the eigenvectors of the points' covariance). A GWS cloud
  // is flat along directions that mix forces and torques, which the
  // coordinate axes miss: on the stable grasps of `bench candidates` the
  // principal axes' first hull leaves fewer rounds to the expansion, 24%
  // fewer epsilon instructions than the 12 coordinate-axis extremes (whose
  // 60 diagonals of pairs as well cost 4% more again: a larger first hull
  // with points the rounds do not need).
  std::vector<char> in(static_cast<std::size_t>(w.cols()), 0);
  auto add_support = [&](const Eigen::Matrix<double, 6, 1>& u) {
    Eigen::Index j = 0;
    (u.transpose() * w).maxCoeff(&j);
    in[static_cast<std::size_t>(j)] = 1;
  };
  const Eigen::MatrixXd centred = w.colwise() - w.rowwise().mean();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> axes(centred * centred.transpose());
  for (int i = 0; i < 6; ++i)
    for (int a = -1; a <= 1; a += 2) add_support(a * axes.eigenvectors().col(i));
  std::vector<FacetPlane> planes;
  std::vector<Eigen::Index> subset;
  for (Eigen::Index j = 0; j < w.cols(); ++j)
    if (in[static_cast<std::size_t>(j)]) subset.push_back(j);
  if (subset.size() == static_cast<std::size_t>(w.cols()) || affine_rank(w(Eigen::all, subset)) < 6)
    return gws_quality(w, /*volume=*/false);  // nothing to save, or a flat start
  IncrementalHull hull(w);
  if (hull.build(subset) != qh_ERRnone) return gws_quality(w, /*volume=*/false);
  std::vector<Eigen::Index> fresh;
  for (int round = 0; round < kEpsilonRounds; ++round) {
    GwsQuality rs;
    if (hull.measure(rs, planes) != qh_ERRnone || rs.width > kEpsilonTolerance * scale || planes.empty()) break;
    // The facets nearest the origin, nearest first.
    const std::size_t near = std::min<std::size_t>(planes.size(), kEpsilonFacetsPerRound);
    std::partial_sort(planes.begin(), planes.begin() + static_cast<std::ptrdiff_t>(near), planes.end(),
                      [](const FacetPlane& a, const FacetPlane& b) { return a.distance < b.distance; });
    // Points of the subset may lie outside its merged facets by up to their
    // width: only what lies farther is new.
    const double margin = tol + rs.width;
    bool grew = false;
    for (std::size_t f = 0; f < near; ++f) {
      Eigen::Index j = 0;
      const double beyond = (planes[f].normal.transpose() * w).maxCoeff(&j) - planes[f].distance;
      if (beyond <= margin) {
        if (f > 0) continue;
        // The nearest facet supports every point: a facet of the whole hull,
        // which contains this one, so no ball larger than its distance fits,
        // and this hull's inscribed ball fits the whole one.
        if (!(planes[0].distance > kEpsilonTolerance * scale)) break;  // not form-closed: the whole hull says by how much
        r.epsilon = planes[0].distance;
        r.volume = 0.0;
        r.facets = rs.facets;
        r.width = rs.width + margin;
        r.rank = 6;
        r.status = GwsStatus::ok;
        return r;
      }
      if (!in[static_cast<std::size_t>(j)]) fresh.push_back(j);
      in[static_cast<std::size_t>(j)] = 1;
    }
    // The new points, in the order found (deterministic).
    bool failed = false;
    for (const Eigen::Index j : fresh) {
      bool added = false;
      if (hull.add(j, &added) != qh_ERRnone) {
        failed = true;
        break;
      }
      grew |= added;
    }
    fresh.clear();
    if (failed || !grew) break;
  }
  return gws_quality(w, /*volume=*/false);
}

GwsQuality gws_quality(const Eigen::MatrixXd& w, bool volume) {
  GwsQuality r;
  if (!valid_points(w, r)) return r;
  // Degeneracy first, by linear algebra: points that do not span R^6 have a
  // hull of no volume, which cannot hold a ball, so epsilon = 0 whatever
  // Qhull would make of them (it stops with "initial simplex is flat").
  // Frictionless contacts, coincident contacts and two-contact pcwf pinches land
  // here. The same rule serves the LP test (strict_closure.hpp).
  r.rank = affine_rank(w);
  if (r.rank < 6) {
    r.status = GwsStatus::degenerate;
    r.message = "the " + std::to_string(r.points) + " wrench points span only " + std::to_string(r.rank) +
                " of 6 dimensions: no wrench-space interior, epsilon = 0";
    return r;
  }
  // Options: "Qx" (exact pre-merges: facets coplanar within rounding are
  // merged while the hull is built; Qhull's default from 5-d up, named so it
  // stays so) keeps every facet plane trustworthy to rounding, which is all
  // epsilon, a min over facet planes, needs; the width check below makes
  // sure. No "Qt": triangulating merged facets changes no facet plane, only
  // the facet count. No "QJ" unless Qhull gives up (below).
  const double scale = coordinate_scale(w);
  std::string log;
  int code = run_qhull(w, "qhull Qx", volume, r, &log);
  if (code == qh_ERRnone && r.width > kEpsilonTolerance * scale) {
    code = qh_ERRwide;
    log = "the hull's facets are " + short_number(r.width) + " wide\n" + log;
  }
  if (code == qh_ERRprec || code == qh_ERRtopology || code == qh_ERRwide) {
    // Soft contacts put their [n;0] generator midway between their torsion
    // poles and their samples on an ellipsoid; such nearly cospherical input
    // makes Qhull stop at a "wide merge" of a duplicated ridge (QH6271) on a
    // few shipped grasps (household-2f mug-06). "QJ" then joggles the points
    // at random (Qhull's fixed default seed: reproducible) by a tiny amount
    // until every facet is simplicial; epsilon and volume carry an error of
    // that order, which width and the message report. ("Q12", allowing wide
    // merges, left a facet 0.19 wide on mug-06, and "Q14" fails elsewhere.)
    std::string joggled_log;
    GwsQuality j = r;
    const int jcode = run_qhull(w, "qhull QJ", volume, j, &joggled_log);
    if (jcode == qh_ERRnone) {
      r = j;
      code = jcode;
      r.message = "joggled input (Qhull QJ, error up to " + short_number(r.width) + ") after: " + first_line(log);
    } else {
      log += joggled_log;
    }
  }
  if (code == qh_ERRsingular) {
    r.status = GwsStatus::degenerate;
    r.epsilon = r.volume = 0.0;
    r.message = "Qhull finds the wrench points flat: " + first_line(log);
    return r;
  }
  if (code != qh_ERRnone || !std::isfinite(r.epsilon) || !std::isfinite(r.volume)) {
    r.status = GwsStatus::error;
    r.epsilon = r.volume = 0.0;
    r.facets = 0;
    r.message = code != qh_ERRnone ? "Qhull failed (exit " + std::to_string(code) + "): " + first_line(log)
                                   : "Qhull returned a non-finite epsilon or volume";
    return r;
  }
  r.status = r.epsilon > kEpsilonTolerance * scale ? GwsStatus::ok : GwsStatus::not_form_closed;
  return r;
}

GwsQuality grasp_quality(const model::HandModel& m, const pool::Grasp& g, const blocks::GraspBlocks& b, bool volume) {
  return gws_quality(gws_wrenches(b, gws_length_scale(m, g)), volume);
}

GwsQuality grasp_epsilon(const model::HandModel& m, const pool::Grasp& g, const blocks::GraspBlocks& b) {
  return gws_epsilon(gws_wrenches(b, gws_length_scale(m, g)));
}

}  // namespace eigenhand::quality
