// The URDF structure check: one tree of links from a single root, with the
// XML's line numbers in every refusal. Hand-made URDFs of other shapes (three
// fingers, a prismatic palm slide) pass; detached cycles, stray parts, links
// with two parents and dangling joint ends are refused naming the links.
#include <gtest/gtest.h>

#include <string>

#include "lib/io/input_error.hpp"
#include "lib/model/urdf_structure.hpp"

using eigenhand::io::InputError;
using eigenhand::model::check_urdf_structure;

namespace {

std::string joint(const std::string& name, const std::string& parent, const std::string& child) {
  return "  <joint name=\"" + name + "\" type=\"revolute\">\n    <parent link=\"" + parent + "\"/>\n    <child link=\"" + child +
         "\"/>\n    <axis xyz=\"0 0 1\"/>\n  </joint>\n";
}

// Line 1 <robot>, then one line per link, then five per joint.
std::string urdf(const std::vector<std::string>& links, const std::string& joints) {
  std::string s = "<robot name=\"hand\">\n";
  for (const auto& l : links) s += "  <link name=\"" + l + "\"/>\n";
  return s + joints + "</robot>\n";
}

InputError error_of(const std::string& text) {
  try {
    check_urdf_structure("hand.urdf", text);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "accepted:\n" << text;
  return InputError("", 0, "");
}

}  // namespace

TEST(UrdfStructure, ATreeOfAnyShapePassesWithItsLines) {
  // Three two-link fingers on a palm: 7 links (lines 2-8), 6 joints (from line 9).
  std::string joints;
  for (const char* f : {"a", "b", "c"})
    joints += joint(std::string(f) + "_1", "palm", std::string(f) + "_1") + joint(std::string(f) + "_2", std::string(f) + "_1", std::string(f) + "_2");
  const auto lines = check_urdf_structure("hand.urdf", urdf({"palm", "a_1", "a_2", "b_1", "b_2", "c_1", "c_2"}, joints));
  EXPECT_EQ(lines.links.size(), 7u);
  EXPECT_EQ(lines.joints.size(), 6u);
  EXPECT_EQ(lines.links.at("palm"), 2);
  EXPECT_EQ(lines.joints.at("a_1"), 9);
  EXPECT_EQ(lines.joints.at("c_2"), 9 + 5 * 5);
}

TEST(UrdfStructure, ADetachedCycleIsRefusedNamingItsLinks) {
  // palm -> f_1 is the hand; x_1 -> x_2 -> x_3 -> x_1 hangs on nothing.
  const std::string text = urdf({"palm", "f_1", "x_1", "x_2", "x_3"}, joint("f_1", "palm", "f_1") + joint("x_1", "x_3", "x_1") +
                                                                       joint("x_2", "x_1", "x_2") + joint("x_3", "x_2", "x_3"));
  const InputError e = error_of(text);
  EXPECT_EQ(e.line(), 12);  // joint x_1, the cycle's first
  EXPECT_EQ(std::string(e.reason()),
            "links 'x_1', 'x_2' and 'x_3' hang in a cycle of joints ('x_1', 'x_2' and 'x_3') detached from the root 'palm': "
            "the links must form one tree from the root (give the cycle's first link a parent on the hand)");
}

TEST(UrdfStructure, AStrayPartIsRefusedNamingIt) {
  const std::string text = urdf({"palm", "f_1", "stray"}, joint("f_1", "palm", "f_1"));
  const InputError e = error_of(text);
  EXPECT_EQ(e.line(), 4);  // <link name="stray">
  EXPECT_EQ(std::string(e.reason()),
            "links 'palm' and 'stray' have no parent joint: the URDF holds parts not connected to each other (connect "
            "'stray' to the hand with a joint, or remove it)");
}

TEST(UrdfStructure, BrokenJointsAreRefusedAtTheirLine) {
  const std::vector<std::string> links = {"palm", "f_1", "f_2"};
  const std::string base = joint("f_1", "palm", "f_1");  // lines 5-9
  InputError e = error_of(urdf(links, base + joint("f_2", "palm", "f_1")));
  EXPECT_EQ(e.line(), 10);
  EXPECT_NE(std::string(e.reason()).find("joint 'f_2': link 'f_1' is already the child of joint 'f_1'"), std::string::npos) << e.what();
  e = error_of(urdf(links, base + joint("f_2", "f_1", "f_9")));
  EXPECT_EQ(e.line(), 10);
  EXPECT_EQ(std::string(e.reason()), "joint 'f_2': child link 'f_9' does not exist");
  e = error_of(urdf(links, base + joint("f_2", "f_2", "f_2")));
  EXPECT_EQ(e.line(), 10);
  EXPECT_EQ(std::string(e.reason()), "joint 'f_2': link 'f_2' is its own parent");
  e = error_of(urdf(links, base + joint("f_1", "f_1", "f_2")));
  EXPECT_EQ(e.line(), 10);
  EXPECT_EQ(std::string(e.reason()), "joint 'f_1': a second joint of that name (line 5 has the first)");
  e = error_of("<robot name=\"hand\">\n  <link name=\"palm\">\n</robot>\n");
  EXPECT_EQ(e.line(), 3);
  EXPECT_NE(std::string(e.reason()).find("not well-formed XML"), std::string::npos) << e.what();
}
