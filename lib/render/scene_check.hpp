// Checks a scene document (eigenhand-scene/1, docs/viewer.md) before it goes into a
// viewer page, so that a page never opens on a scene it cannot draw.
#pragma once

#include <string>

namespace eigenhand::render {

// Parses `text` (read from `file`, for messages) and checks the schema: the format tag,
// units "m", links and objects with vertex triples and in-range triangle indices, and per
// grasp 16-number poses, one link pose per link (also in every trace step), the object
// index (-1 or an object), contacts with a link index, 3-vectors and a cone of 3-vectors,
// a force or null. Throws io::InputError: `FILE:LINE: not JSON ...` for a syntax error,
// else `FILE: FIELD: reason` with FIELD as grasps[1].contacts[0].link.
void check_scene(const std::string& text, const std::string& file);

}  // namespace eigenhand::render
