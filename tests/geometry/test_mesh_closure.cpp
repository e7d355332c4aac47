// mesh_closure against hand counts: a tetrahedron (volume 1/6 of the unit
// corner), the same with a face removed (3 boundary edges), all faces flipped
// (volume -1/6), one face flipped (its 3 edges disagree), a fin on an edge
// (non-manifold); and the shipped object meshes, which are closed and outward.
#include <gtest/gtest.h>

#include <string>

#include "lib/geometry/mesh_closure.hpp"

using namespace eigenhand;
using geometry::closure_problem;
using geometry::mesh_closure;

namespace {

// Corner tetrahedron (0,0,0), (1,0,0), (0,1,0), (0,0,1), wound outward.
geometry::Mesh tetrahedron(Eigen::MatrixX3i faces) {
  Eigen::MatrixX3d v(5, 3);
  v << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1;
  return geometry::make_mesh(v, faces);
}

Eigen::MatrixX3i outward() {
  Eigen::MatrixX3i f(4, 3);
  f << 0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3;
  return f;
}

}  // namespace

TEST(MeshClosure, ClosedOutwardTetrahedron) {
  const auto c = mesh_closure(tetrahedron(outward()));
  EXPECT_TRUE(c.closed());
  EXPECT_NEAR(c.signed_volume, 1.0 / 6.0, 1e-15);
  EXPECT_EQ(closure_problem(c), "");
}

TEST(MeshClosure, OpenInsideOutFlippedAndNonManifold) {
  Eigen::MatrixX3i f = outward();
  const auto open = mesh_closure(tetrahedron(f.topRows(3)));
  EXPECT_EQ(open.boundary_edges, 3);
  EXPECT_EQ(closure_problem(open), "3 boundary edges (the mesh is open)");

  Eigen::MatrixX3i flipped = f;
  flipped.col(1).swap(flipped.col(2));
  const auto inside_out = mesh_closure(tetrahedron(flipped));
  EXPECT_TRUE(inside_out.closed());
  EXPECT_NEAR(inside_out.signed_volume, -1.0 / 6.0, 1e-15);
  EXPECT_EQ(closure_problem(inside_out), "signed volume -0.167 m^3 <= 0 (the mesh is wound inside out: its normals point inward)");

  Eigen::MatrixX3i one = f;
  std::swap(one(3, 1), one(3, 2));
  const auto mixed = mesh_closure(tetrahedron(one));
  EXPECT_EQ(mixed.boundary_edges, 0);
  EXPECT_EQ(mixed.flipped_edges, 3);

  Eigen::MatrixX3i fin(5, 3);
  fin << f, Eigen::RowVector3i(1, 2, 4);  // a fifth triangle on edge 1-2
  const auto fan = mesh_closure(tetrahedron(fin));
  EXPECT_EQ(fan.nonmanifold_edges, 1);
  EXPECT_EQ(fan.boundary_edges, 2);  // the fin's other two edges
}

TEST(MeshClosure, ShippedObjectsAreClosedAndOutward) {
  for (const char* name : {"airplane.obj", "box.obj", "cylinder.obj", "cylinder.off", "cylinder.stl", "cylinder.ply", "flask.obj",
                           "glass.obj", "mug.obj", "phone.obj", "sphere.obj"}) {
    const auto c = mesh_closure(geometry::load_mesh(std::string(EIGENHAND_DATA_DIR) + "/pools/objects/" + name));
    EXPECT_EQ(closure_problem(c), "") << name;
    EXPECT_GT(c.signed_volume, 0) << name;
  }
}
