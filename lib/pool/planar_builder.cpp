#include "lib/pool/planar_builder.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <limits>
#include <stdexcept>

#include "lib/io/number_format.hpp"
#include "lib/model/link_shapes.hpp"
#include "lib/io/input_error.hpp"
#include "lib/io/xml_text.hpp"
#include "lib/model/kinematics.hpp"
#include "lib/model/urdf_structure.hpp"
#include "lib/pool/planar_outline.hpp"

namespace eigenhand::pool {

std::vector<PlanarFinger> planar_fingers(const model::HandModel& m) {
  std::vector<PlanarFinger> fingers;
  auto children = [&](int link) {
    std::vector<int> out;
    for (std::size_t j = 0; j < m.joints.size(); ++j)
      if (m.joints[j].parent_link == link) out.push_back(static_cast<int>(j));
    return out;
  };
  for (const int first : children(0)) {
    PlanarFinger f;
    const std::string& jn = m.joints[static_cast<std::size_t>(first)].name;
    const auto us = jn.rfind('_');
    f.name = us == std::string::npos ? jn : jn.substr(0, us);
    for (int j = first;;) {
      const model::Joint& joint = m.joints[static_cast<std::size_t>(j)];
      const Eigen::Vector3d a = joint.axis;
      const Eigen::Matrix3d r = joint.origin.linear();
      if (joint.type != model::JointType::revolute || std::abs(std::abs(a.z()) - 1.0) > 1e-9 ||
          std::abs(joint.origin.translation().z()) > 1e-12 || std::abs(r(2, 2) - 1.0) > 1e-12)
        throw std::invalid_argument("design '" + m.name + "': joint '" + joint.name +
                                    "' is not a revolute joint about z in the x-y plane; the planar builder needs a planar hand");
      if (joint.mimic >= 0) throw std::invalid_argument("design '" + m.name + "': joint '" + joint.name + "' is a mimic joint, which the planar builder does not support");
      const double sign = -a.z();
      if (f.dofs.empty()) f.inner_sign = sign;
      else if (sign != f.inner_sign)
        throw std::invalid_argument("design '" + m.name + "': the joints of finger '" + f.name + "' do not all flex toward the same side");
      f.dofs.push_back(joint.dof);
      f.links.push_back(joint.child_link);
      const std::vector<int> next = children(joint.child_link);
      if (next.size() > 1)
        throw std::invalid_argument("design '" + m.name + "': link '" + m.links[static_cast<std::size_t>(joint.child_link)].name +
                                    "' branches; the planar builder needs serial fingers");
      if (next.empty()) break;
      j = next[0];
    }
    fingers.push_back(std::move(f));
  }
  if (fingers.empty()) throw std::invalid_argument("design '" + m.name + "' has no fingers");
  return fingers;
}

Eigen::Vector2d PlanarFace::at(double s) const {
  const int other = 1 - along;
  Eigen::Vector2d p;
  p[along] = s;
  p[other] = normal[along] == 0.0 ? a[other] : a[other] - normal[along] * (s - a[along]) / normal[other];
  return p;
}

namespace {

// The line of each <link> element in the URDF, for errors.
std::map<std::string, int> link_lines(const model::HandModel& m) {
  return model::check_urdf_structure(m.urdf_file, io::read_xml_text(m.urdf_file)).links;
}

// The outward normal of edge a -> b of a counterclockwise polygon, exact
// when the edge is axis-aligned.
Eigen::Vector2d edge_normal(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d e = b - a;
  if (e.x() == 0.0) return {e.y() > 0 ? 1.0 : -1.0, 0.0};
  if (e.y() == 0.0) return {0.0, e.x() > 0 ? -1.0 : 1.0};
  return Eigen::Vector2d(e.y(), -e.x()).normalized();
}

PlanarFace make_face(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  PlanarFace f;
  f.a = a;
  f.b = b;
  f.normal = edge_normal(a, b);
  f.along = std::abs(b.x() - a.x()) > std::abs(b.y() - a.y()) ? 0 : 1;
  f.lo = std::min(a[f.along], b[f.along]);
  f.hi = std::max(a[f.along], b[f.along]);
  const Eigen::Vector2d& hi_end = a[f.along] >= b[f.along] ? a : b;
  const Eigen::Vector2d& lo_end = a[f.along] >= b[f.along] ? b : a;
  f.tip_at_hi = hi_end.norm() >= lo_end.norm();
  return f;
}

// The edge of `outline` whose outward normal is nearest `direction` (unit).
int best_edge(const Polygon2& outline, const Eigen::Vector2d& direction, double* dot) {
  int best = -1;
  *dot = -2;
  for (std::size_t i = 0; i < outline.size(); ++i) {
    const double d = edge_normal(outline[i], outline[(i + 1) % outline.size()]).dot(direction);
    if (d > *dot) {
      *dot = d;
      best = static_cast<int>(i);
    }
  }
  return best;
}

}  // namespace

PlanarGeometry planar_geometry(const model::HandModel& m, const std::vector<PlanarFinger>& fingers) {
  const std::vector<geometry::Mesh> meshes = model::load_link_meshes(m);
  const std::map<std::string, int> lines = link_lines(m);
  auto line_of = [&](const std::string& name) {
    const auto it = lines.find(name);
    return it == lines.end() ? 0 : it->second;
  };
  PlanarGeometry g;
  g.outlines.resize(m.links.size());
  g.inner.resize(m.links.size());
  auto outline_of = [&](int link, const char* role) {
    const std::string& name = m.links[static_cast<std::size_t>(link)].name;
    const geometry::Mesh& mesh = meshes[static_cast<std::size_t>(link)];
    if (mesh.triangles.rows() == 0)
      throw io::InputError(m.urdf_file, line_of(name),
                           "link '" + name + "' (" + role + ") has no collision geometry: the planar builder closes the hand on its "
                           "collision shapes (add a <collision> with a box, cylinder, sphere or mesh to the link)");
    Polygon2 o = section_outline(mesh);
    if (o.empty())
      throw io::InputError(m.urdf_file, line_of(name),
                           "link '" + name + "' (" + role + "): its collision geometry does not meet the hand's plane z = 0 in an "
                           "area (move its <collision> <origin> so that it spans z = 0)");
    return o;
  };
  for (const PlanarFinger& f : fingers)
    for (const int l : f.links) {
      const std::string& name = m.links[static_cast<std::size_t>(l)].name;
      Polygon2 o = outline_of(l, "a finger link");
      Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
      for (const auto& v : o) centroid += v;
      centroid /= static_cast<double>(o.size());
      if (!(centroid.norm() > 1e-9))
        throw io::InputError(m.urdf_file, line_of(name),
                             "link '" + name + "': its collision outline is centred on its joint, so it has no inner side to "
                             "close with (the outline must extend from the joint along the finger)");
      const Eigen::Vector2d u = centroid.normalized();
      // a_z z x u, with a_z = -inner_sign: the way a positive angle moves the link.
      const Eigen::Vector2d inward = -f.inner_sign * Eigen::Vector2d(-u.y(), u.x());
      double dot = 0;
      const int e = best_edge(o, inward, &dot);
      if (!(dot > 0.5))
        throw io::InputError(m.urdf_file, line_of(name),
                             "link '" + name + "': its collision outline has no flat face toward its inner side (within 60 degrees "
                             "of the direction a positive joint angle moves it); give it a box or a flat-sided mesh");
      g.inner[static_cast<std::size_t>(l)] = make_face(o[static_cast<std::size_t>(e)], o[(static_cast<std::size_t>(e) + 1) % o.size()]);
      g.outlines[static_cast<std::size_t>(l)] = std::move(o);
    }
  Polygon2 palm = outline_of(0, "the palm, the root link");
  double dot = 0;
  const int e = best_edge(palm, Eigen::Vector2d(0.0, 1.0), &dot);
  const Eigen::Vector2d& a = palm[static_cast<std::size_t>(e)];
  const Eigen::Vector2d& b = palm[(static_cast<std::size_t>(e) + 1) % palm.size()];
  if (a.y() != b.y() || dot != 1.0)
    throw io::InputError(m.urdf_file, line_of(m.links[0].name),
                         "link '" + m.links[0].name + "' (the palm): its collision outline has no flat face toward +y for objects "
                         "to rest on (give it a box with faces along x and y)");
  g.palm_x0 = std::min(a.x(), b.x());
  g.palm_x1 = std::max(a.x(), b.x());
  g.palm_y1 = a.y();
  g.outlines[0] = std::move(palm);
  return g;
}

PlanarGeometry planar_geometry(const model::HandModel& m) { return planar_geometry(m, planar_fingers(m)); }

PlacedShape place_object(const PlanarObject& obj, const PlanarPlacement& p, const PlanarGeometry& g) {
  if (!p.on_palm) return PlacedShape(obj.shape, Eigen::Vector2d(p.x, *p.y), p.rotation);
  // Lowest point of the object placed at y = 0, lifted to the palm's top face.
  const PlacedShape at0(obj.shape, Eigen::Vector2d(p.x, 0.0), p.rotation);
  const double below = at0.support_value(Eigen::Vector2d(0.0, -1.0));  // = -min y
  return PlacedShape(obj.shape, Eigen::Vector2d(p.x, g.palm_y1 + below), p.rotation);
}

namespace {

struct Pose2 {
  Eigen::Matrix2d R;
  Eigen::Vector2d t;
};

Pose2 pose2(const Eigen::Isometry3d& T) { return {T.linear().topLeftCorner<2, 2>(), T.translation().head<2>()}; }

}  // namespace

Polygon2 link_outline(const std::vector<Eigen::Isometry3d>& poses, int link, const PlanarGeometry& g) {
  const Pose2 p = pose2(poses[static_cast<std::size_t>(link)]);
  Polygon2 out;
  for (const Eigen::Vector2d& c : g.outlines[static_cast<std::size_t>(link)]) out.push_back(p.t + p.R * c);
  return out;
}

namespace {

// Contacts of `link` with the object, if its inner face is what touches;
// otherwise an empty list and `why`.
std::vector<Contact> face_contacts(const model::HandModel& m, const std::vector<Eigen::Isometry3d>& poses, int link,
                                   const PlacedShape& shape, const PlanarObject& obj, const PlanarGeometry& g, double tol,
                                   std::string* why) {
  const Pose2 p = pose2(poses[static_cast<std::size_t>(link)]);
  const PlanarFace& face = g.inner[static_cast<std::size_t>(link)];
  const Eigen::Vector2d n = p.R * face.normal;  // face normal, into the object
  const std::string& name = m.links[static_cast<std::size_t>(link)].name;
  const std::vector<Eigen::Vector2d> sup = shape.support_points(-n);
  std::vector<double> ss, gaps;
  for (const auto& s : sup) {
    const Eigen::Vector2d local = p.R.transpose() * (s - p.t);
    gaps.push_back(face.normal.dot(local - face.a));
    ss.push_back(local[face.along]);
  }
  std::sort(ss.begin(), ss.end());
  if (ss.front() > face.hi + tol || ss.back() < face.lo - tol) {
    const bool beyond_hi = ss.front() > face.hi;
    const bool tip = beyond_hi == face.tip_at_hi;
    char buf[240];
    std::snprintf(buf, sizeof buf,
                  "link %s touches the object with the %s corner of its inner face (the object's tangent point on the face line is at "
                  "%c = %.4f m, the face spans [%.4f, %.4f])",
                  name.c_str(), tip ? "tip" : "base", face.along == 0 ? 'x' : 'y', beyond_hi ? ss.front() : ss.back(), face.lo,
                  face.hi);
    *why = buf;
    return {};
  }
  for (const double gap : gaps)
    if (std::abs(gap) > tol) {
      *why = "link " + name + " first touches the object with its tip, base or outer side, not its inner face";
      return {};
    }
  const double lo = std::max(ss.front(), face.lo), hi = std::min(ss.back(), face.hi);
  std::vector<double> at;
  if (hi - lo > tol) at = {lo, hi};
  else at = {std::clamp(0.5 * (lo + hi), face.lo, face.hi)};
  std::vector<Contact> out;
  for (const double s : at) {
    Contact c;
    c.link = link;
    const Eigen::Vector2d q = face.at(s);
    c.position = Eigen::Vector3d(q.x(), q.y(), 0.0);
    c.normal = Eigen::Vector3d(face.normal.x(), face.normal.y(), 0.0);
    c.friction = obj.friction;
    c.model = obj.model;
    c.torsion = obj.model == model::ContactModel::soft ? obj.torsion : 0.0;
    out.push_back(c);
  }
  return out;
}

std::string fmt_angle(double v) { return io::format_significant(v, 4); }

}  // namespace

namespace {

// One placement being closed: what every step reads.
struct PlanarClosing {
  const model::HandModel& m;
  const std::vector<PlanarFinger>& fingers;
  const PlanarGeometry& g;
  const PlanarObject& obj;
  const PlanarPlacement& p;
  const PlacedShape& shape;
  const std::string& file;
  const PlanarBuildSettings& s;
  double tol;
  [[noreturn]] void bad(const std::string& why) const { throw io::InputError(file, p.line, obj.name + ": " + why); }
};

// The placement's start posture (`start`, per finger or for all): zero
// elsewhere; a value outside its joint's limits is an input error.
Eigen::VectorXd start_posture(const PlanarClosing& c) {
  const model::HandModel& m = c.m;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(m.dofs());
  for (const auto& entry : c.p.start) {  // not a structured binding: clang 14 (tests/fuzz) cannot capture one in a lambda
    const std::string& finger = entry.first;
    if (!finger.empty() &&
        std::none_of(c.fingers.begin(), c.fingers.end(), [&](const PlanarFinger& f) { return f.name == finger; }))
      c.bad("start names finger '" + finger + "', which design '" + m.name + "' does not have");
  }
  for (const PlanarFinger& f : c.fingers) {
    auto it = c.p.start.find(f.name);
    if (it == c.p.start.end()) it = c.p.start.find("");
    if (it == c.p.start.end()) continue;
    if (it->second.size() != f.dofs.size())
      c.bad("start posture has " + std::to_string(it->second.size()) + " values, finger '" + f.name + "' has " +
            std::to_string(f.dofs.size()) + " joints");
    for (std::size_t i = 0; i < f.dofs.size(); ++i) {
      const model::Joint& j = m.joints[static_cast<std::size_t>(m.dof_joints[static_cast<std::size_t>(f.dofs[i])])];
      const double v = it->second[i];
      if (v < j.lower || v > j.upper)
        c.bad("start value " + fmt_angle(v) + " of joint '" + j.name + "' is outside its limits [" + fmt_angle(j.lower) +
              ", " + fmt_angle(j.upper) + "]");
      q[f.dofs[i]] = v;
    }
  }
  return q;
}

// The object must not reach into the palm (its lowest point, y, returned),
// nor the open fingers into it.
double check_clear_start(const PlanarClosing& c, const Eigen::VectorXd& q, std::vector<Eigen::Isometry3d>& poses) {
  const double min_y = -c.shape.support_value(Eigen::Vector2d(0.0, -1.0));
  if (min_y < c.g.palm_y1 - c.tol)
    c.bad("the object reaches below the palm's top face (lowest point y = " + fmt_angle(min_y) +
          " m); raise it or use 'on_palm: true'");
  model::forward_kinematics(c.m, q, poses);
  for (const PlanarFinger& f : c.fingers)
    for (const int l : f.links)
      if (c.shape.separation(link_outline(poses, l, c.g)) <= c.tol)
        c.bad("at the start posture link " + c.m.links[static_cast<std::size_t>(l)].name +
              " already touches or overlaps the object; move the object or open the finger with 'start'");
  return min_y;
}

// Contacts on the palm's top face where the object rests on it (lowest point
// min_y within the tolerance): the ends of the supported span, or its middle.
std::vector<Contact> palm_contacts(const PlanarClosing& c, double min_y) {
  std::vector<Contact> contacts;
  if (min_y > c.g.palm_y1 + c.tol) return contacts;
  std::vector<double> xs;
  for (const auto& sp : c.shape.support_points(Eigen::Vector2d(0.0, -1.0))) xs.push_back(sp.x());
  std::sort(xs.begin(), xs.end());
  const double lo = std::max(xs.front(), c.g.palm_x0), hi = std::min(xs.back(), c.g.palm_x1);
  if (hi < lo - c.tol) return contacts;
  std::vector<double> at;
  if (hi - lo > c.tol) at = {lo, hi};
  else at = {0.5 * (lo + hi)};
  for (const double x : at) {
    Contact k;
    k.link = 0;
    k.position = Eigen::Vector3d(x, c.g.palm_y1, 0.0);
    k.normal = Eigen::Vector3d(0.0, 1.0, 0.0);
    k.friction = c.obj.friction;
    k.model = c.obj.model;
    k.torsion = c.obj.model == model::ContactModel::soft ? c.obj.torsion : 0.0;
    contacts.push_back(k);
  }
  return contacts;
}

// Closes one finger joint by joint: each turns (scan, then bisection) until
// a link it carries touches; the touching links get their face contacts and
// the next joint beyond them turns. A joint that reaches its limit untouched
// rests on its stop. Returns the reason the grasp is rejected, or "".
std::string close_finger(const PlanarClosing& c, const PlanarFinger& f, Eigen::VectorXd& q,
                         std::vector<Eigen::Isometry3d>& poses, PlanarGrasp& out, std::vector<Contact>& contacts,
                         bool& pinch) {
  const model::HandModel& m = c.m;
  const std::size_t n = f.dofs.size();
  bool touched = false;
  for (std::size_t j = 0; j < n;) {
    const int dof = f.dofs[j];
    const double upper = m.joints[static_cast<std::size_t>(m.dof_joints[static_cast<std::size_t>(dof)])].upper;
    // Separation of the links the turning joint carries, at joint angle t.
    auto min_sep = [&](double t) {
      q[dof] = t;
      model::forward_kinematics(m, q, poses);
      double sep = std::numeric_limits<double>::infinity();
      for (std::size_t k = j; k < n; ++k) sep = std::min(sep, c.shape.separation(link_outline(poses, f.links[k], c.g)));
      return sep;
    };
    double t = q[dof], lo = 0, hi = 0;
    bool found = false;
    while (t < upper) {
      const double tn = std::min(t + c.s.scan_step, upper);
      if (min_sep(tn) <= 0) {
        lo = t;
        hi = tn;
        found = true;
        break;
      }
      t = tn;
    }
    if (!found) {  // the joint reaches its limit untouched and rests on its stop; the next one turns
      q[dof] = upper;
      out.grasp.stops.emplace_back(dof, +1);
      ++j;
      continue;
    }
    while (hi - lo > c.s.angle_tolerance) {
      const double mid = 0.5 * (lo + hi);
      if (mid <= lo || mid >= hi) break;
      (min_sep(mid) <= 0 ? hi : lo) = mid;
    }
    // Which links touch: those overlapping at hi. The posture stays at lo.
    min_sep(hi);
    std::vector<std::size_t> touching;
    for (std::size_t k = j; k < n; ++k)
      if (c.shape.separation(link_outline(poses, f.links[k], c.g)) <= 0) touching.push_back(k);
    min_sep(lo);
    if (touching.empty()) touching.push_back(n - 1);  // cannot happen: min_sep(hi) <= 0
    for (const std::size_t k : touching) {
      std::string why;
      const std::vector<Contact> fc = face_contacts(m, poses, f.links[k], c.shape, c.obj, c.g, c.tol, &why);
      if (fc.empty()) return why;
      contacts.insert(contacts.end(), fc.begin(), fc.end());
      if (k + 1 != n) pinch = false;
    }
    touched = true;
    j = touching.back() + 1;
  }
  if (!touched) return "finger " + f.name + " closes fully without touching the object";
  return "";
}

// Final posture: no link inside the object, the fingers apart. Returns the
// reason the grasp is rejected, or "".
std::string check_final_posture(const PlanarClosing& c, const Eigen::VectorXd& q, std::vector<Eigen::Isometry3d>& poses) {
  const model::HandModel& m = c.m;
  model::forward_kinematics(m, q, poses);
  for (const PlanarFinger& f : c.fingers)
    for (const int l : f.links)
      if (c.shape.separation(link_outline(poses, l, c.g)) < -c.tol)
        return "link " + m.links[static_cast<std::size_t>(l)].name + " passes through the object";
  for (std::size_t a = 0; a < c.fingers.size(); ++a)
    for (std::size_t b = a + 1; b < c.fingers.size(); ++b)
      for (const int la : c.fingers[a].links)
        for (const int lb : c.fingers[b].links)
          if (convex_separation(link_outline(poses, la, c.g), link_outline(poses, lb, c.g)) < -c.tol)
            return "the fingers collide (links " + m.links[static_cast<std::size_t>(la)].name + " and " +
                   m.links[static_cast<std::size_t>(lb)].name + " overlap)";
  return "";
}

}  // namespace

PlanarGrasp close_planar(const model::HandModel& m, const std::vector<PlanarFinger>& fingers, const PlanarGeometry& g,
                         const PlanarObject& obj, const PlanarPlacement& p, int index, const std::string& file,
                         const PlanarBuildSettings& s) {
  const PlacedShape shape = place_object(obj, p, g);
  const PlanarClosing c{m, fingers, g, obj, p, shape, file, s, s.contact_tolerance};

  PlanarGrasp out;
  out.line = p.line;
  char idbuf[16];
  std::snprintf(idbuf, sizeof idbuf, "%02d", index);
  out.grasp.id = obj.name + "-" + idbuf;
  out.grasp.object = obj.name;
  out.grasp.object_origin = Eigen::Vector3d(shape.centre().x(), shape.centre().y(), 0.0);
  out.grasp.line = p.line;

  Eigen::VectorXd q = start_posture(c);
  std::vector<Eigen::Isometry3d> poses;
  const double min_y = check_clear_start(c, q, poses);
  std::vector<Contact> contacts = palm_contacts(c, min_y);
  out.palm = !contacts.empty();

  auto reject = [&](const std::string& why) {
    out.closed = false;
    out.reason = why;
    out.grasp.q = q;
    out.grasp.contacts = contacts;
    return out;
  };
  bool pinch = true;
  for (const PlanarFinger& f : fingers)
    if (const std::string why = close_finger(c, f, q, poses, out, contacts, pinch); !why.empty()) return reject(why);
  out.pinch = pinch;
  if (const std::string why = check_final_posture(c, q, poses); !why.empty()) return reject(why);

  out.closed = true;
  out.grasp.q = q;
  std::sort(out.grasp.stops.begin(), out.grasp.stops.end());  // dof order, as the pool format keeps them
  out.grasp.contacts = std::move(contacts);
  return out;
}

PlanarGrasp close_planar(const model::HandModel& m, const PlanarObject& obj, const PlanarPlacement& p, int index,
                         const std::string& file, const PlanarBuildSettings& s) {
  const std::vector<PlanarFinger> fingers = planar_fingers(m);
  return close_planar(m, fingers, planar_geometry(m, fingers), obj, p, index, file, s);
}

std::vector<PlanarGrasp> build_planar_grasps(const model::HandModel& m, const PlanarObjects& objects, const PlanarBuildSettings& s) {
  if (objects.design && *objects.design != m.name)
    throw io::InputError(objects.file, objects.design_line, "objects are meant for design '" + *objects.design + "', not '" + m.name + "'");
  const std::vector<PlanarFinger> fingers = planar_fingers(m);
  const PlanarGeometry g = planar_geometry(m, fingers);
  std::vector<PlanarGrasp> out;
  for (const PlanarObject& obj : objects.objects) {
    int index = 0;
    for (const PlanarPlacement& p : obj.placements) out.push_back(close_planar(m, fingers, g, obj, p, ++index, objects.file, s));
  }
  return out;
}

}  // namespace eigenhand::pool
