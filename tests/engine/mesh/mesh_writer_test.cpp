#include "engine/mesh/mesh_writer.h"

#include <gtest/gtest.h>

#include <cstring>

#include "common/atomic_file.h"
#include "common/error.h"
#include "engine/mesh/height_field_mesh.h"
#include "engine/mesh/mesh_loader.h"
#include "support/temp_dir.h"

namespace engine {
namespace {

MeshLoadOptions quiet() {
  MeshLoadOptions options;
  options.log_warnings = false;
  return options;
}

TEST(MeshWriter, BinaryStlHasHeaderCountAndUnitNormals) {
  test_support::TempDir dir;
  const TriMesh mesh = make_named_surface("bowl", 3);
  write_mesh(mesh, dir.path() / "bowl.stl");
  const std::string bytes = common::read_file(dir.path() / "bowl.stl");
  ASSERT_EQ(bytes.size(), 84u + 50u * 18u);
  std::uint32_t count = 0;
  std::memcpy(&count, bytes.data() + 80, 4);
  EXPECT_EQ(count, 18u);
  float normal[3];
  std::memcpy(normal, bytes.data() + 84, 12);
  EXPECT_NEAR(normal[0] * normal[0] + normal[1] * normal[1] + normal[2] * normal[2], 1.0, 1e-6);
  EXPECT_GT(normal[2], 0);  // the generated faces face up and keep their order
}

TEST(MeshWriter, ObjAndPlyRoundTripThroughTheLoader) {
  test_support::TempDir dir;
  const TriMesh mesh = make_named_surface("holed", 12);
  for (const char* name : {"holed.obj", "holed.ply", "holed.STL"}) {
    write_mesh(mesh, dir.path() / name);
    const LoadedMesh loaded = load_mesh(dir.path() / name, quiet());
    EXPECT_EQ(loaded.report.triangles_kept, static_cast<std::int64_t>(mesh.n_faces())) << name;
    EXPECT_EQ(loaded.report.vertices, static_cast<std::int64_t>(mesh.n_vertices())) << name;
    EXPECT_EQ(loaded.report.boundary_loops, 2) << name;
  }
}

TEST(MeshWriter, SkipsDeletedFacesAndTheirVertices) {
  test_support::TempDir dir;
  TriMesh mesh = make_named_surface("dome", 2);  // 8 faces, 9 vertices
  mesh.delete_face(TriMesh::FaceHandle(0), true);
  write_mesh(mesh, dir.path() / "cut.ply");
  const LoadedMesh loaded = load_mesh(dir.path() / "cut.ply", quiet());
  EXPECT_EQ(loaded.report.triangles_kept, 7);
}

TEST(MeshWriter, RejectsUnknownFormatAndUnwritablePath) {
  test_support::TempDir dir;
  const TriMesh mesh = make_named_surface("dome", 2);
  EXPECT_THROW(write_mesh(mesh, dir.path() / "mesh.3mf"), common::InputError);
  EXPECT_THROW(write_mesh(mesh, dir.path() / "no" / "such" / "folder" / "m.stl"), common::RuntimeError);
}

}  // namespace
}  // namespace engine
