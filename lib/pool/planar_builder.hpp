// Grasps of planar objects by a planar hand of serial fingers (such as
// designs/gripper2f), built by closing the fingers on each placement of each
// object the way an underactuated finger wraps (thesis §6.4.2 builds its pool by
// hand in GraspIt!; this is the automatic counterpart).
//
// Closing model, per finger, from its start posture (all joints 0 unless the
// placement says otherwise):
//   * the proximal joint turns first (toward flexion, the finger's inner side),
//     carrying the whole finger rigidly;
//   * when a link touches the object, its joint and every joint proximal to it
//     stop; the joint just distal to it then turns, carrying the links beyond;
//   * a joint that reaches its upper limit without a touch stops there (it
//     rests on its stop, and the grasp says so: pool key `stops`) and the
//     next joint turns;
//   * so a fingertip touch (the distal link first) ends the closing at once.
// The fingers close independently (a pulley lets one finger flex on while the
// other is blocked).
//
// Geometry is exact and 2-D, read from the design's URDF (docs/conventions.md,
// "Planar pools"): each link's shape is the outline of its collision geometry
// in the plane z = 0 (planar_outline.hpp: for boxes exactly the box; for
// cylinders, spheres and meshes the convex hull of their tessellated
// section), with the design's `links: {length:}` stretch applied
// (model::load_link_meshes); the palm's is the root link's. A link's inner
// face is the edge of its outline whose outward normal is nearest the inner
// direction: the way a positive joint angle moves the link, a_z z x u with
// a_z the joint axis's z and u the unit vector from the joint to the
// outline's centroid (for gripper2f's left finger, axis -z and u = +y: the
// face x = +w/2). The palm's top face is the edge of its outline facing +y.
// For each turning joint the touch angle is the first root of the
// separation between the object and the outlines of the links it carries
// (PlacedShape::separation, which has the sign of the signed distance): a
// scan in steps of `scan_step` brackets the first sign change, bisection
// narrows it to `angle_tolerance` (1e-12 rad; at the fingertip's 0.12 m reach
// that is ~1e-13 m). The touching link must meet the object with its inner
// face: the object's support point in the direction of the face normal lies
// on the face line (within `contact_tolerance`) and inside the face's extent;
// a touch by a link's tip, outer side or a face-end corner rejects the
// closing, as does a finger that closes fully without touching, a link
// passing through the object, or two fingers overlapping.
//
// Contacts: at the touching point of the inner face, normal = the face normal
// (into the object), both in the link frame, z = 0; a flat object edge lying
// flush on a face gives two contacts at the ends of the overlapping segment.
// A palm contact (normal +y) wherever the object rests on the palm's top face
// (choose it by placement: on_palm: true). object_origin = the object's
// centre. Contact friction, model and torsion come from the object.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "lib/model/hand_model.hpp"
#include "lib/pool/planar_objects.hpp"
#include "lib/pool/pool.hpp"

namespace eigenhand::pool {

struct PlanarFinger {
  std::string name;       // prefix of its joints' names ("left" for left_1..left_3)
  std::vector<int> dofs;  // proximal to distal
  std::vector<int> links;  // the child link of each of those joints
  double inner_sign = 1;  // -z component of its joints' axes: +1 when a positive angle turns them clockwise
};

// The serial fingers of a planar hand: chains of revolute joints about +-z
// starting at the root. Throws std::invalid_argument otherwise.
std::vector<PlanarFinger> planar_fingers(const model::HandModel& m);

// A flat face of a link's outline, in the link frame.
struct PlanarFace {
  Eigen::Vector2d a, b;       // its ends
  Eigen::Vector2d normal;     // unit, out of the link (exact for axis-aligned faces)
  int along = 1;              // the coordinate that runs along it (0: x, 1: y): the larger of |b - a|'s
  double lo = 0, hi = 0;      // that coordinate's range on the face
  bool tip_at_hi = true;      // the end at `hi` is the one farther from the link's origin (its joint)
  // The point of the face's line whose `along` coordinate is s (the other
  // coordinate taken from the line, exactly a's when the face is axis-aligned).
  Eigen::Vector2d at(double s) const;
};

struct PlanarGeometry {
  std::vector<Polygon2> outlines;  // per link (model.links), in its frame, counterclockwise; empty if not used
  std::vector<PlanarFace> inner;   // per link: a finger link's inner face
  double palm_x0 = 0, palm_x1 = 0;  // the palm's top face in the base frame: x in [palm_x0, palm_x1]
  double palm_y1 = 0;               // at y = palm_y1, normal +y
};

// The outlines and faces of the design's collision geometry. Throws
// io::InputError (the URDF, the link's line) for a finger link or palm
// without collision geometry, one that does not meet the plane z = 0, a link
// whose outline has no face on its inner side, or a palm without a flat face
// toward +y.
PlanarGeometry planar_geometry(const model::HandModel& m, const std::vector<PlanarFinger>& fingers);
PlanarGeometry planar_geometry(const model::HandModel& m);

struct PlanarBuildSettings {
  double scan_step = 0.002;          // rad: sweep step that brackets the first touch
  double angle_tolerance = 1e-12;    // rad: bisection stops below this bracket width
  double contact_tolerance = 1e-9;   // m: gaps below this count as touching
};

struct PlanarGrasp {
  Grasp grasp;          // id NAME-NN, object NAME, posture, contacts (complete only when closed)
  int line = 0;         // the placement's line in the objects file
  bool closed = false;  // false: the closing was rejected, see reason
  std::string reason;
  bool pinch = false;   // every finger touches with its distal link only
  bool palm = false;    // the object rests on the palm (palm contacts)
};

// The object placed in the base frame (on_palm resolved: its bottom on the palm's top face).
PlacedShape place_object(const PlanarObject& obj, const PlanarPlacement& p, const PlanarGeometry& g);

// A link's outline in the base frame (counterclockwise corners).
Polygon2 link_outline(const std::vector<Eigen::Isometry3d>& poses, int link, const PlanarGeometry& g);

// Closes the fingers on one placement. Throws io::InputError (file, the
// placement's line) if the start posture is invalid or already overlaps the
// object, or if the object reaches below the palm's top face; a closing that
// goes wrong is returned with closed = false and the reason. The first form
// reads the geometry from the design's URDF on every call.
PlanarGrasp close_planar(const model::HandModel& m, const std::vector<PlanarFinger>& fingers, const PlanarGeometry& g,
                         const PlanarObject& obj, const PlanarPlacement& p, int index, const std::string& file,
                         const PlanarBuildSettings& s = {});
PlanarGrasp close_planar(const model::HandModel& m, const PlanarObject& obj, const PlanarPlacement& p, int index,
                         const std::string& file, const PlanarBuildSettings& s = {});

// Every placement of every object, in file order.
std::vector<PlanarGrasp> build_planar_grasps(const model::HandModel& m, const PlanarObjects& objects,
                                             const PlanarBuildSettings& s = {});

}  // namespace eigenhand::pool
