// The bulk half-edge builder against OpenMesh's add_face, handle for handle: generated surfaces, a shuffled
// soup (add_face then meets a vertex's triangles in several fans before they join), a closed surface, an
// unused point; and the soups it must leave to add_face.
#include "engine/mesh/halfedge_builder.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>

#include "engine/mesh/height_field_mesh.h"
#include "engine/mesh/mesh_assembly.h"

namespace engine {
namespace {

TriMesh by_add_face(const TriangleSoup& soup) {
  TriMesh mesh;
  for (const Vec3& p : soup.points_mm) mesh.add_vertex({p.x, p.y, p.z});
  for (const auto& t : soup.triangles) {
    const auto face =
        mesh.add_face(TriMesh::VertexHandle(static_cast<int>(t[0])), TriMesh::VertexHandle(static_cast<int>(t[1])),
                      TriMesh::VertexHandle(static_cast<int>(t[2])));
    EXPECT_TRUE(face.is_valid());
  }
  return mesh;
}

void expect_same_kernel(const TriMesh& a, const TriMesh& b) {
  ASSERT_EQ(a.n_vertices(), b.n_vertices());
  ASSERT_EQ(a.n_edges(), b.n_edges());
  ASSERT_EQ(a.n_faces(), b.n_faces());
  for (const auto v : a.vertices()) {
    ASSERT_EQ(a.halfedge_handle(v), b.halfedge_handle(v)) << "vertex " << v.idx();
    ASSERT_EQ(a.point(v), b.point(v)) << "vertex " << v.idx();
  }
  for (const auto h : a.halfedges()) {
    ASSERT_EQ(a.to_vertex_handle(h), b.to_vertex_handle(h)) << "half-edge " << h.idx();
    ASSERT_EQ(a.face_handle(h), b.face_handle(h)) << "half-edge " << h.idx();
    ASSERT_EQ(a.next_halfedge_handle(h), b.next_halfedge_handle(h)) << "half-edge " << h.idx();
    ASSERT_EQ(a.prev_halfedge_handle(h), b.prev_halfedge_handle(h)) << "half-edge " << h.idx();
  }
  for (const auto f : a.faces()) ASSERT_EQ(a.halfedge_handle(f), b.halfedge_handle(f)) << "face " << f.idx();
}

void expect_built_as_add_face(const TriangleSoup& soup) {
  TriMesh built;
  ASSERT_TRUE(build_manifold_mesh(soup, built));
  expect_same_kernel(by_add_face(soup), built);
}

TEST(HalfedgeBuilder, GeneratedSurfacesAreBuiltAsAddFaceBuildsThem) {
  for (const std::string& name : named_surfaces()) {
    SCOPED_TRACE(name);
    expect_built_as_add_face(soup_from_mesh(make_named_surface(name, 14)));
  }
}

TEST(HalfedgeBuilder, AShuffledSoupIsBuiltAsAddFaceBuildsIt) {
  TriangleSoup soup = soup_from_mesh(make_named_surface("holed", 30));
  std::mt19937 random(2026);
  for (int round = 0; round < 5; ++round) {
    std::shuffle(soup.triangles.begin(), soup.triangles.end(), random);
    for (auto& t : soup.triangles) std::rotate(t.begin(), t.begin() + random() % 3, t.end());  // same turn
    expect_built_as_add_face(soup);
  }
}

TEST(HalfedgeBuilder, AClosedSurfaceAndAnUnusedPointAreBuiltAsAddFaceBuildsThem) {
  // An octahedron: every vertex inside a closed fan; point 6 is used by no triangle.
  TriangleSoup soup;
  soup.points_mm = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}, {5, 5, 5}};
  soup.triangles = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  expect_built_as_add_face(soup);
  std::mt19937 random(7);
  for (int round = 0; round < 20; ++round) {
    std::shuffle(soup.triangles.begin(), soup.triangles.end(), random);
    expect_built_as_add_face(soup);
  }
}

TEST(HalfedgeBuilder, NonManifoldOrInconsistentSoupsAreLeftToAddFace) {
  const std::vector<Vec3> points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}, {0, 0, 1}};
  const auto refused = [&](std::vector<std::array<std::int64_t, 3>> triangles) {
    TriangleSoup soup;
    soup.points_mm.assign(points.begin(), points.end());
    soup.triangles.assign(triangles.begin(), triangles.end());
    TriMesh mesh;
    EXPECT_FALSE(build_manifold_mesh(soup, mesh));
    EXPECT_EQ(mesh.n_vertices(), 0u);
  };
  refused({{0, 1, 2}, {0, 3, 4}});             // two fans meet at vertex 0 only
  refused({{0, 1, 2}, {1, 0, 4}, {0, 1, 5}});  // a third triangle on edge 0-1
  refused({{0, 1, 2}, {0, 1, 4}});             // both run edge 0-1 the same way
  // Two closed fans round vertex 0 (two tetrahedra's tips on one point): counts alone cannot tell.
  TriangleSoup cones;
  cones.points_mm = {{0, 0, 0}, {1, 0, 1}, {0, 1, 1}, {-1, -1, 1}, {1, 0, -1}, {0, 1, -1}, {-1, -1, -1}};
  cones.triangles = {{0, 1, 2}, {0, 2, 3}, {0, 3, 1}, {1, 3, 2}, {0, 5, 4}, {0, 6, 5}, {0, 4, 6}, {4, 5, 6}};
  TriMesh mesh;
  EXPECT_FALSE(build_manifold_mesh(cones, mesh));
}

}  // namespace
}  // namespace engine
