// The scene of one closing of `eigenhand simulate` (read back by closing_record.hpp): the
// hand at its final posture with the object mesh at its pose, the final contacts with their
// cones and normal forces, and the closing's steps as the scene's trace.
#pragma once

#include "lib/geometry/mesh.hpp"
#include "lib/render/closing_record.hpp"
#include "lib/render/scene.hpp"

namespace eigenhand::render {

// `object_mesh` in the object's own frame (m); `object_name` names it. The grasp's status is
// the closing's outcome; a contact's force is its normal force along its normal (the JSON
// holds no tangential part), none where the JSON has none. The wrench is left unset.
Scene closing_scene(const model::HandModel& m, const geometry::Mesh& object_mesh, const std::string& object_name,
                    const ClosingRecord& closing, int friction_edges);

}  // namespace eigenhand::render
