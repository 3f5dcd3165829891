#include "engine/mesh/mesh_loader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "common/error.h"
#include "engine/mesh/height_field_mesh.h"
#include "engine/mesh/mesh_writer.h"
#include "support/temp_dir.h"

namespace engine {
namespace {

MeshLoadOptions quiet() {
  MeshLoadOptions options;
  options.log_warnings = false;
  return options;
}

std::string ascii_stl_square(double jitter = 0) {
  // Two facets of the unit square, each listing its own corners (a soup); corner (1,1) moved by `jitter`.
  std::ostringstream text;
  text.precision(17);
  text << "solid square\n"
       << " facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n   vertex 1 1 0\n"
       << "  endloop\n endfacet\n"
       << " facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex " << 1 + jitter << " " << 1 + jitter
       << " 0\n   vertex 0 1 0\n  endloop\n endfacet\nendsolid square\n";
  return text.str();
}

void expect_all_faces_up(const TriMesh& mesh) {
  for (const auto f : mesh.faces()) EXPECT_GT(mesh.normal(f)[2], 0) << "face " << f.idx();
}

TEST(MeshLoader, ReadsAsciiStlAndWeldsTheSoup) {
  test_support::TempDir dir;
  const LoadedMesh loaded = load_mesh(dir.write("square.stl", ascii_stl_square()), quiet());
  EXPECT_EQ(loaded.report.triangles_in, 2);
  EXPECT_EQ(loaded.report.triangles_kept, 2);
  EXPECT_EQ(loaded.report.vertices, 4);
  EXPECT_EQ(loaded.report.welded_vertices, 2);
  EXPECT_EQ(loaded.report.components, 1);
  EXPECT_EQ(loaded.report.boundary_loops, 1);
  EXPECT_TRUE(loaded.report.warnings.empty());
  EXPECT_DOUBLE_EQ(loaded.report.bbox_max_mm.x, 1);
  EXPECT_NEAR(loaded.report.weld_tolerance_mm, 1e-7 * std::sqrt(2.0), 1e-15);
}

TEST(MeshLoader, WeldsWithinToleranceOnlyRelativeToTheBox) {
  test_support::TempDir dir;
  // 1e-8 mm off: within 1e-7 of the 1.4 mm diagonal, welded into one square.
  const LoadedMesh near = load_mesh(dir.write("near.stl", ascii_stl_square(1e-8)), quiet());
  EXPECT_EQ(near.report.vertices, 4);
  EXPECT_EQ(near.report.boundary_loops, 1);
  // 1e-3 mm off: two triangles that only share one corner.
  const LoadedMesh far = load_mesh(dir.write("far.stl", ascii_stl_square(1e-3)), quiet());
  EXPECT_EQ(far.report.vertices, 5);
  EXPECT_EQ(far.report.components, 2);
}

TEST(MeshLoader, ReadsBinaryStlWrittenByTheWriter) {
  test_support::TempDir dir;
  const auto path = dir.path() / "dome.stl";
  write_mesh(make_named_surface("dome", 10), path);
  EXPECT_EQ(std::filesystem::file_size(path), 84u + 50u * 200u);
  const LoadedMesh loaded = load_mesh(path, quiet());
  EXPECT_EQ(loaded.report.triangles_kept, 200);
  EXPECT_EQ(loaded.report.vertices, 121);
  EXPECT_EQ(loaded.report.faces_flipped, 0);
  EXPECT_EQ(loaded.report.faces_not_visible_from_top, 0);
  expect_all_faces_up(loaded.mesh);
}

TEST(MeshLoader, ReadsObjPolygonsAndFlipsADownFacingSurface) {
  test_support::TempDir dir;
  // A quad listed clockwise seen from above (normal -Z) and a triangle next to it, also clockwise.
  const auto path = dir.write("quad.obj", "# test\nv 0 0 1\nv 0 1 1\nv 1 1 1\nv 1 0 1\nv 2 0 1\nf 1 2 3 4\nf 4 3 5\n");
  const LoadedMesh loaded = load_mesh(path, quiet());
  EXPECT_EQ(loaded.report.triangles_in, 3);
  EXPECT_EQ(loaded.report.triangles_kept, 3);
  EXPECT_EQ(loaded.report.faces_flipped, 3);
  expect_all_faces_up(loaded.mesh);
}

TEST(MeshLoader, OrientsAnInconsistentFaceLikeItsNeighbours) {
  test_support::TempDir dir;
  // Strip of three triangles; the middle one is listed the other way round.
  const auto path =
      dir.write("strip.off", "OFF\n5 3 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n2 1 0\n3 0 1 2\n3 1 2 3\n3 1 4 3\n");
  const LoadedMesh loaded = load_mesh(path, quiet());
  EXPECT_EQ(loaded.report.faces_flipped, 1);
  EXPECT_EQ(loaded.report.components, 1);
  EXPECT_EQ(loaded.report.boundary_loops, 1);
  EXPECT_EQ(loaded.report.non_manifold_edges, 0);
  expect_all_faces_up(loaded.mesh);
}

TEST(MeshLoader, ReadsPlyAndOffWithTheSameResult) {
  test_support::TempDir dir;
  const TriMesh source = make_named_surface("saddle", 6);
  write_mesh(source, dir.path() / "saddle.ply");
  const LoadedMesh ply = load_mesh(dir.path() / "saddle.ply", quiet());
  EXPECT_EQ(ply.report.triangles_kept, 72);
  EXPECT_EQ(ply.report.vertices, 49);
  EXPECT_EQ(ply.report.welded_vertices, 0);
  // Vertices are renumbered in first-use order; every source vertex is found again (OpenMesh's readers
  // pass coordinates as float, so 1e-5 relative is what survives a round trip).
  for (const auto v : source.vertices()) {
    double nearest = 1e9;
    for (const auto w : ply.mesh.vertices()) nearest = std::min(nearest, (ply.mesh.point(w) - source.point(v)).norm());
    EXPECT_LT(nearest, 1e-5) << "vertex " << v.idx();
  }
  std::ostringstream off;
  off << "OFF\n49 72 0\n";
  off.precision(17);
  for (const auto v : source.vertices())
    off << source.point(v)[0] << " " << source.point(v)[1] << " " << source.point(v)[2] << "\n";
  for (const auto f : source.faces()) {
    off << "3";
    for (const auto v : source.fv_range(f)) off << " " << v.idx();
    off << "\n";
  }
  const LoadedMesh from_off = load_mesh(dir.write("saddle.OFF", off.str()), quiet());
  EXPECT_EQ(from_off.report.triangles_kept, 72);
  EXPECT_EQ(from_off.report.boundary_loops, 1);
}

TEST(MeshLoader, ClosedSolidIsOrientedOutwardsAndItsBottomIsReported) {
  test_support::TempDir dir;
  // Unit cube, every face listed inwards (clockwise from outside).
  const auto path = dir.write("cube.off",
                              "OFF\n8 12 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
                              "3 0 1 2\n3 0 2 3\n3 4 6 5\n3 4 7 6\n3 0 5 1\n3 0 4 5\n"
                              "3 1 6 2\n3 1 5 6\n3 2 7 3\n3 2 6 7\n3 3 4 0\n3 3 7 4\n");
  const LoadedMesh loaded = load_mesh(path, quiet());
  EXPECT_EQ(loaded.report.boundary_loops, 0);
  EXPECT_EQ(loaded.report.faces_flipped, 12);
  for (const auto f : loaded.mesh.faces()) {
    const auto centre = loaded.mesh.calc_face_centroid(f) - TriMesh::Point(0.5, 0.5, 0.5);
    EXPECT_GT(OpenMesh::dot(loaded.mesh.normal(f), centre), 0) << "face " << f.idx() << " points inwards";
  }
  EXPECT_EQ(loaded.report.faces_not_visible_from_top, 2);  // the bottom; the walls stay reachable
  ASSERT_EQ(loaded.report.warnings.size(), 1u);
  EXPECT_NE(loaded.report.warnings[0].find("not visible from +Z"), std::string::npos);
}

TEST(MeshLoader, ReportsAFaceUnderAnOverhang) {
  test_support::TempDir dir;
  // A small upward triangle 5 mm below a large one: a cutter from +Z cannot reach it.
  const auto path =
      dir.write("overhang.obj", "v -5 -5 10\nv 5 -5 10\nv 0 5 10\nv -1 -1 5\nv 1 -1 5\nv 0 1 5\nf 1 2 3\nf 4 5 6\n");
  const LoadedMesh loaded = load_mesh(path, quiet());
  EXPECT_EQ(loaded.report.components, 2);
  EXPECT_EQ(loaded.report.faces_not_visible_from_top, 1);
  ASSERT_EQ(loaded.report.warnings.size(), 1u);
  EXPECT_NE(loaded.report.warnings[0].find("1 under other faces"), std::string::npos);
  EXPECT_NE(loaded.report.warnings[0].find("(0.0000, -0.3333, 5.0000)"), std::string::npos);
}

}  // namespace
}  // namespace engine

namespace engine {
namespace {

// A binary STL of 10,000,000 triangles as a sparse file: the 84-byte header, then a hole up to the size the
// count demands (no disk used). Its triangles are all zeros; only the header decides.
std::filesystem::path sparse_ten_million_stl(const test_support::TempDir& dir) {
  constexpr std::uint32_t count = 10'000'000;
  std::string header(84, '\0');
  std::memcpy(header.data(), "sparse binary STL", 17);
  std::memcpy(header.data() + 80, &count, 4);
  const auto path = dir.write("ten-million.stl", header);
  std::filesystem::resize_file(path, 84 + 50ull * count);
  return path;
}

TEST(MeshVertexLimit, TenMillionTriangleBinaryStlIsRejectedFromItsHeader) {
  test_support::TempDir dir;
  const auto path = sparse_ten_million_stl(dir);
  MeshLoadOptions options = quiet();
  options.vertex_limit = 5'000'000;  // the shipped machine profile's [job] vertex_limit
  const auto start = std::chrono::steady_clock::now();
  try {
    load_mesh(path, options);
    FAIL() << "a 10M-triangle STL passed vertex_limit 5000000";
  } catch (const common::InputError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("vertex_limit 5000000"), std::string::npos) << message;
    EXPECT_NE(message.find("10000000 triangles"), std::string::npos) << message;
    EXPECT_NE(message.find(path.string()), std::string::npos) << message;
  }
  // Before reading: 500 MB of triangles are never touched.
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 1.0);
}

TEST(MeshVertexLimit, HeaderAtTheLimitPassesAndWeldedVerticesAreCheckedAfterwards) {
  // A flat 10 x 10 grid: 200 triangles (header estimate 102 vertices), 121 vertices after welding.
  test_support::TempDir dir;
  GridSpec grid;
  grid.cells_x = grid.cells_y = 10;
  const auto path = dir.path() / "grid.stl";
  write_mesh(make_height_field_mesh([](double, double) { return 0.0; }, grid), path);
  MeshLoadOptions options = quiet();
  options.vertex_limit = 110;
  try {
    load_mesh(path, options);
    FAIL() << "121 welded vertices passed vertex_limit 110";
  } catch (const common::InputError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("121 vertices after welding"), std::string::npos) << message;
    EXPECT_NE(message.find("vertex_limit 110"), std::string::npos) << message;
  }
  options.vertex_limit = 101;  // below the header's 200 / 2 + 2: rejected before reading
  try {
    load_mesh(path, options);
    FAIL() << "200 triangles passed vertex_limit 101";
  } catch (const common::InputError& error) {
    EXPECT_NE(std::string(error.what()).find("200 triangles means about 102 vertices"), std::string::npos)
        << error.what();
  }
  options.vertex_limit = 121;
  EXPECT_EQ(load_mesh(path, options).report.vertices, 121);
  options.vertex_limit = 0;  // no limit
  EXPECT_EQ(load_mesh(path, options).report.vertices, 121);
}

TEST(MeshVertexLimit, InMemoryAndTextMeshesAreCheckedAfterWelding) {
  MeshLoadOptions options = quiet();
  options.vertex_limit = 3;
  test_support::TempDir dir;
  // The ASCII square: 6 corners welded to 4.
  EXPECT_THROW(load_mesh(dir.write("square.stl", ascii_stl_square()), options), common::InputError);
  options.vertex_limit = 4;
  EXPECT_EQ(load_mesh(dir.write("square4.stl", ascii_stl_square()), options).report.vertices, 4);
  options.vertex_limit = 100;
  EXPECT_THROW(prepare_mesh(make_named_surface("dome", 10), "dome", options), common::InputError);
}

}  // namespace
}  // namespace engine
