// Components, boundary loops and the warnings of mesh preparation, on generated surfaces and small soups.
#include "engine/mesh/mesh_analysis.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "engine/mesh/height_field_mesh.h"
#include "engine/mesh/mesh_loader.h"
#include "engine/mesh/mesh_writer.h"
#include "support/temp_dir.h"

namespace engine {
namespace {

MeshLoadOptions quiet() {
  MeshLoadOptions options;
  options.log_warnings = false;
  return options;
}

TriMesh soup(const std::vector<Vec3>& points, const std::vector<std::array<int, 3>>& faces) {
  // Each face on its own vertices, as an STL would list them.
  TriMesh mesh;
  for (const auto& f : faces) {
    TriMesh::VertexHandle v[3];
    for (int k = 0; k < 3; ++k) v[k] = mesh.add_vertex({points[f[k]].x, points[f[k]].y, points[f[k]].z});
    mesh.add_face(v[0], v[1], v[2]);
  }
  return mesh;
}

bool has_warning(const MeshReport& report, const std::string& words) {
  for (const auto& line : report.warnings)
    if (line.find(words) != std::string::npos) return true;
  return false;
}

TEST(MeshAnalysis, ComponentsAndBoundaryLoopsOfGeneratedSurfaces) {
  struct Case {
    const char* name;
    std::int64_t components, loops;
  };
  for (const Case& c : {Case{"dome", 1, 1}, Case{"two-areas", 2, 2}, Case{"holed", 1, 2}, Case{"jittered", 1, 1},
                        Case{"long-thin", 1, 1}}) {
    const LoadedMesh loaded = prepare_mesh(make_named_surface(c.name, 20), c.name, quiet());
    EXPECT_EQ(loaded.report.components, c.components) << c.name;
    EXPECT_EQ(loaded.report.boundary_loops, c.loops) << c.name;
    EXPECT_EQ(loaded.report.faces_flipped, 0) << c.name;
    EXPECT_EQ(loaded.report.faces_not_visible_from_top, 0) << c.name;
    EXPECT_TRUE(loaded.report.warnings.empty()) << c.name << ": " << loaded.report.warnings.front();
  }
}

TEST(MeshAnalysis, SoupFileOfTwoAreasIsWeldedBackIntoTwoAreas) {
  test_support::TempDir dir;
  const TriMesh source = make_named_surface("two-areas", 16);
  write_mesh(source, dir.path() / "two.stl");
  const LoadedMesh loaded = load_mesh(dir.path() / "two.stl", quiet());
  EXPECT_EQ(loaded.report.vertices, static_cast<std::int64_t>(source.n_vertices()));
  EXPECT_EQ(loaded.report.welded_vertices,
            3 * static_cast<std::int64_t>(source.n_faces()) - static_cast<std::int64_t>(source.n_vertices()));
  EXPECT_EQ(loaded.report.components, 2);
  EXPECT_EQ(loaded.report.boundary_loops, 2);
}

TEST(MeshAnalysis, UpsideDownSurfaceIsTurnedOver) {
  TriMesh mesh = make_named_surface("saddle", 8);
  TriMesh reversed;
  for (const auto v : mesh.vertices()) reversed.add_vertex(mesh.point(v));
  for (const auto f : mesh.faces()) {
    std::vector<TriMesh::VertexHandle> corners(mesh.fv_range(f).begin(), mesh.fv_range(f).end());
    reversed.add_face(corners[0], corners[2], corners[1]);
  }
  const LoadedMesh loaded = prepare_mesh(reversed, "reversed", quiet());
  EXPECT_EQ(loaded.report.faces_flipped, 128);
  for (const auto f : loaded.mesh.faces()) EXPECT_GT(loaded.mesh.normal(f)[2], 0);
}

TEST(MeshAnalysis, DegenerateAndDuplicateTrianglesAreDroppedWithAWarning) {
  const std::vector<Vec3> p = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {2, 0, 0}};
  // Square, a zero-area sliver along its bottom edge (0,1,4 are collinear), and the first face again.
  const LoadedMesh loaded = prepare_mesh(soup(p, {{0, 1, 2}, {0, 2, 3}, {0, 1, 4}, {0, 1, 2}}), "soup", quiet());
  EXPECT_EQ(loaded.report.triangles_in, 4);
  EXPECT_EQ(loaded.report.triangles_kept, 2);
  EXPECT_EQ(loaded.report.degenerate_dropped, 2);
  EXPECT_TRUE(
      has_warning(loaded.report, "1 degenerate (zero-area) triangles dropped, first at (0.0000, 0.0000, 0.0000)"));
  EXPECT_TRUE(has_warning(loaded.report, "1 duplicate triangles dropped"));
  EXPECT_EQ(loaded.report.vertices, 4);
}

TEST(MeshAnalysis, NonManifoldEdgeIsSplitAndReported) {
  // Three faces on the edge (0,0,0)-(1,0,0): two in the plane and a fin standing up.
  const std::vector<Vec3> p = {{0, 0, 0}, {1, 0, 0}, {0.5, 1, 0}, {0.5, -1, 0}, {0.5, 0, 1}};
  const LoadedMesh loaded = prepare_mesh(soup(p, {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}}), "fin", quiet());
  EXPECT_EQ(loaded.report.non_manifold_edges, 1);
  EXPECT_EQ(loaded.report.triangles_kept, 3);  // split apart, not lost
  EXPECT_TRUE(has_warning(loaded.report, "1 non-manifold edges"));
  EXPECT_TRUE(has_warning(loaded.report, "first at (0.0000, 0.0000, 0.0000)"));
}

TEST(MeshAnalysis, BowtieVertexIsReported) {
  // Two triangles touching only at the origin.
  const std::vector<Vec3> p = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {-1, 0, 0}, {-1, -1, 0}};
  const LoadedMesh loaded = prepare_mesh(soup(p, {{0, 1, 2}, {0, 3, 4}}), "bowtie", quiet());
  EXPECT_EQ(loaded.report.non_manifold_vertices, 1);
  EXPECT_EQ(loaded.report.components, 2);
  EXPECT_TRUE(has_warning(loaded.report, "1 non-manifold vertices"));
}

double signed_xy_area(const TriMesh& mesh, const std::vector<TriMesh::VertexHandle>& loop) {
  double twice = 0;
  for (std::size_t k = 0; k < loop.size(); ++k) {
    const auto a = mesh.point(loop[k]), b = mesh.point(loop[(k + 1) % loop.size()]);
    twice += a[0] * b[1] - b[0] * a[1];
  }
  return twice / 2;
}

TEST(MeshAnalysis, BoundaryLoopsRunRimsCounterClockwiseAndHolesClockwise) {
  const TriMesh dome = make_named_surface("dome", 4);
  const auto rim = boundary_loops(dome);
  ASSERT_EQ(rim.size(), 1u);
  EXPECT_EQ(rim[0].size(), 16u);
  EXPECT_NEAR(signed_xy_area(dome, rim[0]), 100.0 * 100.0, 1e-6);

  const TriMesh holed = make_named_surface("holed", 24);
  const auto loops = boundary_loops(holed);
  ASSERT_EQ(loops.size(), 2u);
  const double a0 = signed_xy_area(holed, loops[0]), a1 = signed_xy_area(holed, loops[1]);
  EXPECT_NEAR(std::max(a0, a1), 100.0 * 100.0, 1e-6);
  EXPECT_LT(std::min(a0, a1), -3.14 * 15 * 15 * 0.8);  // the hole, clockwise, about pi 15^2
  EXPECT_GT(std::min(a0, a1), -3.15 * 15 * 15 * 1.6);
}

TEST(MeshAnalysis, FaceComponentsNumberTheSeparateAreas) {
  const TriMesh two = make_named_surface("two-areas", 20);
  int count = 0;
  const std::vector<int> component = face_components(two, count);
  ASSERT_EQ(count, 2);
  for (const auto f : two.faces()) {
    const double x = two.calc_face_centroid(f)[0];
    EXPECT_EQ(component[static_cast<std::size_t>(f.idx())], x < 0 ? component[0] : 1 - component[0]);
  }
}

TEST(MeshAnalysis, DirectAnalysisOfAHoledPlate) {
  const MeshAnalysis analysis = analyse_mesh(make_named_surface("holed", 24));
  EXPECT_EQ(analysis.components, 1);
  EXPECT_EQ(analysis.boundary_loops, 2);
  EXPECT_EQ(analysis.non_manifold_vertices, 0);
  EXPECT_EQ(analysis.faces_facing_down + analysis.faces_under_other_faces, 0);
}

// Three faces: a plate, a facet 1 mm above its centroid, and that facet's twin facing down. The soup's ray
// test (run beside the assembly) flags the plate alone and matches the mesh's own, face for face.
TEST(MeshAnalysis, RayTestOfTheSoupMatchesTheAssembledMesh) {
  TriangleSoup soup;
  soup.points_mm = {{0, 0, 0}, {10, 0, 0}, {0, 10, 0}, {2, 2, 1}, {6, 2, 1}, {2, 6, 1}};
  soup.triangles = {{0, 1, 2}, {3, 4, 5}, {3, 5, 4}};
  const std::vector<char> from_soup = faces_covered_from_above(face_corners(soup));
  EXPECT_EQ(from_soup, (std::vector<char>{1, 0, 0}));  // the down face is not tested; the up facet is on top

  TriMesh mesh;
  for (const Vec3& p : soup.points_mm) mesh.add_vertex({p.x, p.y, p.z});
  mesh.add_face(TriMesh::VertexHandle(0), TriMesh::VertexHandle(1), TriMesh::VertexHandle(2));
  mesh.add_face(TriMesh::VertexHandle(3), TriMesh::VertexHandle(4), TriMesh::VertexHandle(5));
  for (int k = 3; k < 6; ++k) {  // the twin on its own corners (copied first: add_vertex may move the points)
    const TriMesh::Point corner = mesh.point(TriMesh::VertexHandle(k));
    mesh.add_vertex(corner);
  }
  mesh.add_face(TriMesh::VertexHandle(6), TriMesh::VertexHandle(8), TriMesh::VertexHandle(7));
  mesh.update_face_normals();
  EXPECT_EQ(faces_covered_from_above(face_corners(mesh)), from_soup);
  const MeshAnalysis given = analyse_mesh(mesh, &from_soup), own = analyse_mesh(mesh);
  EXPECT_EQ(given.faces_facing_down, 1);
  EXPECT_EQ(given.faces_under_other_faces, 1);
  EXPECT_EQ(own.faces_facing_down, given.faces_facing_down);
  EXPECT_EQ(own.faces_under_other_faces, given.faces_under_other_faces);
  EXPECT_NEAR(given.first_hidden_face_mm.x, 10.0 / 3, 1e-12);  // the plate's centroid, face 0
  EXPECT_EQ(given.components, 3);
}

}  // namespace
}  // namespace engine
