// The scene as JSON (format eigenhand-scene/1), the exchange format of
// pictures and viewers:
//   {"format": "eigenhand-scene/1", "units": "m", "force_scale_m_per_N": S,
//    "links": [{"name", "vertices": [x,y,z,...] (link frame), "faces": [i,j,k,...]}],
//    "objects": [same, object frame],
//    "grasps": [{"id", "status", "object": index or -1, "object_pose": [16, column-major 4x4],
//                "link_poses": [[16], ...], "numbers": {KEY_UNIT: value},
//                "contacts": [{"link", "point", "normal", "friction", "cone": [[3], ...], "force": [3] or null}],
//                "wrench": {"force", "torque"} or null, "trace": [{"t", "link_poses"}] (only when there is one)}]}
// Numbers are written shortest-round-trip (io::shortest_json_numbers); a
// non-finite number is null. Equal scenes give equal bytes.
#pragma once

#include <string>

#include "lib/render/scene.hpp"

namespace eigenhand::render {

std::string scene_json(const Scene& scene);

}  // namespace eigenhand::render
