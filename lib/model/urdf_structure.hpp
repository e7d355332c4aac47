// The link-joint structure of a URDF, read with the XML's line numbers: a
// hand is one tree of links hanging from a single root. urdfdom keeps the
// part reachable from its root and drops the rest without a word (a cycle of
// joints detached from the root vanished, and the design's springs on those
// joints then read "unknown joint"), and it reports a second root without
// naming a line; this check names the links and the lines instead.
#pragma once

#include <map>
#include <string>

namespace eigenhand::model {

struct UrdfLines {
  std::map<std::string, int> links, joints;  // name -> 1-based line of its element
};

// Checks that the URDF text (read from `urdf_file`, for messages) is one tree:
// every joint's parent and child links exist, no link is the child of two
// joints, exactly one link (the root) has no parent joint, and every link is
// reached from it. Throws io::InputError at the line of the offending element
// (an XML syntax error at TinyXML's line). Returns the lines of every link and
// joint, for later messages.
UrdfLines check_urdf_structure(const std::string& urdf_file, const std::string& text);

}  // namespace eigenhand::model
