// The collision shapes of a hand's links as triangle meshes: the URDF's
// primitives (box, cylinder, sphere) tessellated (lib/geometry/primitives.hpp)
// and its mesh files loaded, all merged into one mesh per link in that link's
// frame.
#pragma once

#include <vector>

#include "lib/geometry/mesh.hpp"
#include "lib/geometry/primitives.hpp"
#include "lib/model/hand_model.hpp"

namespace eigenhand::model {

// The collision geometry of every link of `model` (indexed like model.links),
// read from the model's URDF: a link without <collision> gets an empty mesh.
// Mesh filenames are relative to the URDF's folder, or package://NAME/...
// resolved through model.package_path (model::resolve_package_uri);
// <mesh scale> is applied. Throws io::InputError (URDF path, 0, what).
std::vector<geometry::Mesh> load_link_meshes(const HandModel& model, const geometry::Tessellation& tessellation = {});

}  // namespace eigenhand::model
