// Planar hands of the tests' own making, written as a URDF and a design
// file into a scratch folder: fingers of box links in the x-y plane, so that
// every face the builder and the geometry check use is known from the
// numbers here.
#pragma once

#include <sstream>
#include <string>
#include <vector>

#include "tests/support/temp_files.hpp"

namespace eigenhand::test::planar_hands {

inline constexpr double kJointRadius = 0.004;  // r: a link's box starts r past its joint and ends r before the next
inline constexpr double kHalfWidth = 0.006;    // box x in [-kHalfWidth, kHalfWidth]

struct FingerSpec {
  std::string name;
  double base_x = 0;          // first joint at (base_x, base_y) in the palm frame
  double base_y = 0;
  double yaw = 0;             // rotation of the first joint's frame about z
  double axis_z = -1;         // -1: a positive angle turns the finger clockwise (flexion toward +x when it points +y)
  std::vector<double> boxes;  // box lengths along the link's y, proximal to distal (m)
  std::vector<bool> collision;  // per link (empty: every link has its box)
};

// The URDF: a palm box x in [-palm/2, palm/2], y in [-0.02, 0], and each
// finger's links: box y in [r, r + L_i], x in [-w/2, w/2], z in [-0.01, 0.01];
// joint i + 1 at y = 2 r + L_i of link i.
inline std::string urdf(const std::string& name, const std::vector<FingerSpec>& fingers, double palm = 0.072,
                        bool palm_collision = true) {
  std::ostringstream s;
  s.precision(17);
  s << "<?xml version=\"1.0\"?>\n<robot name=\"" << name << "\">\n  <link name=\"palm\">\n";
  if (palm_collision)
    s << "    <collision><origin xyz=\"0 -0.01 0\" rpy=\"0 0 0\"/><geometry><box size=\"" << palm << " 0.02 0.02\"/></geometry></collision>\n";
  s << "  </link>\n";
  for (const FingerSpec& f : fingers) {
    std::string parent = "palm";
    for (std::size_t i = 0; i < f.boxes.size(); ++i) {
      const std::string link = f.name + "_" + std::to_string(i + 1);
      const double b = f.boxes[i];
      s << "  <link name=\"" << link << "\">\n";
      if (f.collision.empty() || f.collision[i])
        s << "    <collision><origin xyz=\"0 " << kJointRadius + 0.5 * b << " 0\" rpy=\"0 0 0\"/><geometry><box size=\""
          << 2 * kHalfWidth << " " << b << " 0.02\"/></geometry></collision>\n";
      s << "  </link>\n";
      s << "  <joint name=\"" << link << "\" type=\"revolute\">\n    <parent link=\"" << parent << "\"/>\n    <child link=\"" << link
        << "\"/>\n";
      if (i == 0) s << "    <origin xyz=\"" << f.base_x << " " << f.base_y << " 0\" rpy=\"0 0 " << f.yaw << "\"/>\n";
      else s << "    <origin xyz=\"0 " << 2 * kJointRadius + f.boxes[i - 1] << " 0\" rpy=\"0 0 0\"/>\n";
      s << "    <axis xyz=\"0 0 " << f.axis_z << "\"/>\n    <limit lower=\"-1.0\" upper=\"1.3\" effort=\"10\" velocity=\"10\"/>\n  </joint>\n";
      parent = link;
    }
  }
  s << "</robot>\n";
  return s.str();
}

// Writes NAME.urdf and NAME.yaml (the design: a spring of 1e-3 N m/rad on
// every joint, with `extra` appended) into `dir`; returns the design file.
inline std::string write_hand(const TempDir& dir, const std::string& name, const std::vector<FingerSpec>& fingers,
                              const std::string& extra = "", double palm = 0.072, bool palm_collision = true) {
  dir.write(name + ".urdf", urdf(name, fingers, palm, palm_collision));
  std::string springs = "springs:\n";
  for (const FingerSpec& f : fingers)
    for (std::size_t i = 0; i < f.boxes.size(); ++i)
      springs += "  " + f.name + "_" + std::to_string(i + 1) + ": {stiffness: 0.001, rest: 0}\n";
  return dir.write(name + ".yaml", "format: eigenhand-design/1\nname: " + name + "\nurdf: " + name + ".urdf\n" + springs + extra);
}

// Left and right fingers mirrored about x = 0, bases at -+0.03.
inline std::vector<FingerSpec> mirrored(const std::vector<double>& boxes) {
  return {{"left", -0.03, 0, 0, -1, boxes, {}}, {"right", 0.03, 0, 0, 1, boxes, {}}};
}

}  // namespace eigenhand::test::planar_hands
