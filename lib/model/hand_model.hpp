// The hand model: kinematic tree (from URDF) plus what URDF cannot say
// (springs, tendons, actuators, design parameters, analysis defaults).
// Built once by load_design() and never changed afterwards; everything that
// depends on a posture lives in a per-thread workspace (lib/blocks).
#pragma once

#include <Eigen/Geometry>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "lib/model/linear_expr.hpp"

namespace eigenhand::model {

enum class JointType { revolute, prismatic, fixed };
enum class ContactModel { pcwf, soft };
const char* to_string(ContactModel m);
bool contact_model_from_string(const std::string& s, ContactModel* out);

struct Link {
  std::string name;
  int parent_joint = -1;  // index into joints; -1 for the root
  // The design's `links: NAME: {length: EXPR}` stretches the link along the
  // direction of its child joint's origin (unit, in the link frame) by this
  // factor: the child joint's origin, the collision geometry
  // (model::load_link_meshes) and the routing points on the link, as
  // p + (stretch - 1) (p . u) u. 1: the URDF's link.
  Eigen::Vector3d stretch_axis = Eigen::Vector3d::UnitZ();
  double stretch = 1.0;
};

struct Joint {
  std::string name;
  JointType type = JointType::fixed;
  int parent_link = -1;
  int child_link = -1;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // child frame at q = 0, in the parent frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();           // unit, in the child frame
  double lower = 0.0, upper = 0.0;  // a master's range is narrowed by its mimic joints' limits (load_design)
  int dof = -1;  // index into the posture vector; -1 for fixed and mimic joints
  // A URDF <mimic> joint moves with its master: q = multiplier * q_master +
  // offset. It has no dof of its own (dof = -1); mimic_dof is the master's.
  int mimic = -1;      // index into joints of the master; -1 if not a mimic joint
  int mimic_dof = -1;  // the master's dof
  double multiplier = 1.0, offset = 0.0;

  // The dof that drives this joint and d q_joint / d q_dof: (dof, 1), the
  // master's (mimic_dof, multiplier), or (-1, 0) for a fixed joint.
  int driving_dof() const { return dof >= 0 ? dof : mimic_dof; }
  double dof_factor() const { return dof >= 0 ? 1.0 : (mimic >= 0 ? multiplier : 0.0); }
  // The joint's position for posture q (0 for a fixed joint).
  template <class Vec>
  double position(const Vec& q) const {
    if (dof >= 0) return q[dof];
    return mimic >= 0 ? multiplier * q[mimic_dof] + offset : 0.0;
  }
};

struct Parameter {
  std::string name;
  double value = 0.0;
  bool free = false;
  double min = -std::numeric_limits<double>::infinity(), max = std::numeric_limits<double>::infinity();
  int value_offset = -1;  // where its value is written in the design file, so
  int value_length = 0;   // that an optimized copy changes only that text
  bool used = false;      // named by some expression of the design
  bool folded = false;    // a fixed factor of a product: its load-time value is folded into
                          // coefficients, so it cannot vary (free it in the design, or reload
                          // with an override, instead)
};

struct Spring {  // per dof: tau = -k (q - rest)
  LinearExpr stiffness;
  LinearExpr rest;
};

struct RoutingPoint {
  int link = -1;
  LinearExpr x, y, z;  // in the link frame
};

// A constant moment arm (thesis §6.4.1, App. B): a pulley of radius a on a
// revolute joint adds -a q to the tendon length, so tension delta gives the
// joint the torque delta a (positive = flexion), linear in a.
struct TendonPulley {
  int joint = -1;  // index into joints (revolute)
  int dof = -1;    // the dof that drives that joint (a mimic joint's master's)
  LinearExpr radius;
};

struct Tendon {
  std::string name;
  int actuator = -1;
  double ratio = 1.0;  // tendon tension = ratio * actuator tension (pulley splits)
  std::vector<RoutingPoint> points;   // none, or at least 2
  std::vector<TendonPulley> pulleys;  // a tendon has at least one pulley or 2 points
};

struct Actuator {
  std::string name;
  double force = 1.0;  // default tension for analysis with a fixed tendon force, N
};

struct HandModel {
  std::string name;
  std::string design_file, urdf_file;
  std::vector<Link> links;    // links[0] is the root (palm, base frame)
  std::vector<Joint> joints;  // parents before children (depth first, by name)
  std::vector<int> dof_joints;  // dof index -> joint index
  std::vector<Spring> springs;  // per dof
  std::vector<Actuator> actuators;
  std::vector<Tendon> tendons;
  std::vector<Parameter> parameters;
  std::map<std::string, int> parameter_index;

  double length_scale = 0.05;      // rho in W = diag(1,1,1,1/rho,...)
  double stable_tolerance = 1e-6;  // relative to the total normal force
  double grasp_force = 0.1;        // total normal force per grasp in the design QP, N
  ContactModel contact_model = ContactModel::soft;  // for pool contacts that name none
  // Folders that package://NAME/... mesh paths resolve through
  // (model::resolve_package_uri), in search order.
  std::vector<std::string> package_path;
  std::vector<std::string> warnings;  // "FILE:LINE: what" for the caller to report (stderr, JSON warnings)

  int dofs() const { return static_cast<int>(dof_joints.size()); }
  int link_index(const std::string& name) const;   // -1 if absent
  int joint_index(const std::string& name) const;  // -1 if absent
  std::vector<double> parameter_values() const;
};

// Actuation with parameters substituted: what the per-grasp blocks need.
struct ResolvedActuation {
  Eigen::VectorXd stiffness, rest;  // per dof
  struct Route {
    int actuator;
    double ratio;
    std::vector<int> links;
    std::vector<Eigen::Vector3d> points;  // in link frames
    struct Pulley {
      int dof;
      double radius;  // length contribution -radius * q[dof] + constant
      double constant = 0.0;  // -r * offset for a pulley of radius r on a mimic joint (radius = r * multiplier)
    };
    std::vector<Pulley> pulleys;
  };
  std::vector<Route> routes;
  int actuators = 0;
};
ResolvedActuation resolve_actuation(const HandModel& model, const std::vector<double>& parameter_values);

}  // namespace eigenhand::model
