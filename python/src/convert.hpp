// What several bindings share: the Python-side holders of a design and a
// pool, thread counts, meshes given as a path or as arrays, and status codes.
#pragma once

#include <pybind11/pybind11.h>

#include <memory>
#include <string>
#include <vector>

#include "lib/geometry/mesh.hpp"
#include "lib/model/hand_model.hpp"
#include "lib/pool/pool.hpp"
#include "lib/sim/closing.hpp"

namespace eigenhand::python {

// A loaded design; Python's eigenhand.Design. Immutable once loaded, shared
// by every pool and result made from it.
using DesignPtr = std::shared_ptr<model::HandModel>;

// A pool and the design its link and joint indices refer to; eigenhand.Pool.
struct PoolHolder {
  DesignPtr design;
  pool::Pool pool;
};
using PoolPtr = std::shared_ptr<PoolHolder>;

// The ReportContext-style JSON text of a result as a Python dict (json.loads).
pybind11::object json_dict(const std::string& text);

// Throws std::invalid_argument (Python ValueError) when `pool` was not made
// for `design` (another file, or another number of links or joints).
void check_pool_design(const model::HandModel& design, const PoolHolder& pool);

// Threads for a call: 0 or None means every core (as the CLI's default).
int thread_count(const pybind11::object& threads);

// An object mesh: a path (str or os.PathLike), read and checked as the CLI's
// --object is (closed and outward, unless allow_open; scaled to metres), or a
// pair (vertices (n,3) float, faces (m,3) int). Needs the GIL.
geometry::Mesh mesh_argument(const pybind11::object& mesh, bool allow_open, double scale);

// Closing settings from a dict of the CLI's closing flags (names with _),
// checked (bind_sim.cpp).
sim::ClosingSettings closing_settings_from(const pybind11::dict& d);

// The file a path argument names (str or os.PathLike).
std::string path_argument(const pybind11::handle& path);

}  // namespace eigenhand::python
