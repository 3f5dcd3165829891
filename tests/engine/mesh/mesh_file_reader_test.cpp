// Every way load_mesh (through read_mesh_file) refuses a file: one InputError line naming the file and what is wrong.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <string>

#include "common/atomic_file.h"
#include "common/error.h"
#include "engine/mesh/height_field_mesh.h"
#include "engine/mesh/mesh_loader.h"
#include "engine/mesh/mesh_writer.h"
#include "support/temp_dir.h"

namespace engine {
namespace {

// Runs load_mesh and returns the InputError message ("" when it did not throw one).
std::string rejection(const std::filesystem::path& path) {
  MeshLoadOptions options;
  options.log_warnings = false;
  try {
    load_mesh(path, options);
  } catch (const common::InputError& error) {
    const std::string message = error.what();
    EXPECT_EQ(message.find('\n'), std::string::npos) << "not one line: " << message;
    EXPECT_NE(message.find(path.string()), std::string::npos) << "file not named: " << message;
    return message;
  }
  return "";
}

std::string binary_stl_of_dome(const test_support::TempDir& dir) {
  const auto path = dir.path() / "dome.stl";
  write_mesh(make_named_surface("dome", 4), path);
  return common::read_file(path);
}

TEST(MeshRejection, MissingFile) {
  test_support::TempDir dir;
  EXPECT_NE(rejection(dir.path() / "nothing.stl").find("no such file"), std::string::npos);
}

TEST(MeshRejection, EmptyFileAndEmptyMesh) {
  test_support::TempDir dir;
  EXPECT_NE(rejection(dir.write("zero.stl", "")).find("empty"), std::string::npos);
  EXPECT_NE(rejection(dir.write("solid.stl", "solid nothing\nendsolid nothing\n")).find("empty"), std::string::npos);
  EXPECT_NE(rejection(dir.write("points.obj", "v 0 0 0\nv 1 0 0\n")).find("empty mesh"), std::string::npos);
}

TEST(MeshRejection, UnknownExtensionAndFolder) {
  test_support::TempDir dir;
  EXPECT_NE(rejection(dir.write("part.step", "ISO-10303-21;")).find("unknown mesh format"), std::string::npos);
  std::filesystem::create_directories(dir.path() / "folder.stl");
  EXPECT_NE(rejection(dir.path() / "folder.stl").find("folder"), std::string::npos);
}

TEST(MeshRejection, TruncatedBinaryStl) {
  test_support::TempDir dir;
  const std::string full = binary_stl_of_dome(dir);
  const std::string cut = rejection(dir.write("cut.stl", full.substr(0, full.size() - 20)));
  EXPECT_NE(cut.find("truncated"), std::string::npos) << cut;
  EXPECT_NE(cut.find("32 triangles"), std::string::npos) << cut;
  EXPECT_NE(rejection(dir.write("header.stl", full.substr(0, 60))).find("truncated"), std::string::npos);
  // A binary header that happens to start with "solid" is still checked as binary.
  std::string solid_header = full;
  std::memcpy(solid_header.data(), "solid binary", 12);
  EXPECT_NE(rejection(dir.write("solidbin.stl", solid_header.substr(0, full.size() - 50))).find("truncated"),
            std::string::npos);
  EXPECT_EQ(rejection(dir.write("solidbin-ok.stl", solid_header)), "");
}

TEST(MeshRejection, NonFiniteCoordinates) {
  test_support::TempDir dir;
  std::string stl = binary_stl_of_dome(dir);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(stl.data() + 84 + 50 * 5 + 12 + 4, &nan, 4);  // triangle 6, first corner's y
  const std::string binary = rejection(dir.write("nan.stl", stl));
  EXPECT_NE(binary.find("non-finite"), std::string::npos) << binary;
  EXPECT_NE(binary.find("triangle 6"), std::string::npos) << binary;
  const std::string obj = rejection(dir.write("nan.obj", "v 0 0 0\nv 1 0 nan\nv 0 1 0\nf 1 2 3\n"));
  EXPECT_NE(obj.find(":2: non-finite"), std::string::npos) << obj;
  const std::string ascii =
      rejection(dir.write("inf.stl",
                          "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 -inf\nvertex 0 1 0\n"
                          "endloop\nendfacet\nendsolid s\n"));
  EXPECT_NE(ascii.find(":5: non-finite"), std::string::npos) << ascii;
  const std::string off = rejection(dir.write("nan.off", "OFF\n3 1 0\n0 0 0\n1 0 0\nNaN 1 0\n3 0 1 2\n"));
  EXPECT_NE(off.find(":5: non-finite"), std::string::npos) << off;
}

TEST(MeshRejection, NoNonDegenerateTriangle) {
  test_support::TempDir dir;
  // Collinear corners and a repeated corner: nothing that can be cut.
  const std::string message =
      rejection(dir.write("flat.obj", "v 0 0 0\nv 1 1 1\nv 2 2 2\nv 5 5 5\nf 1 2 3\nf 1 1 4\n"));
  EXPECT_NE(message.find("no non-degenerate triangle"), std::string::npos) << message;
}

TEST(MeshRejection, FaceNamingAMissingVertex) {
  test_support::TempDir dir;
  EXPECT_NE(rejection(dir.write("bad.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n")), "");
}

TEST(MeshRejection, InMemoryMeshWithNaN) {
  TriMesh mesh;
  mesh.add_face(mesh.add_vertex({0, 0, 0}), mesh.add_vertex({1, 0, std::nan("")}), mesh.add_vertex({0, 1, 0}));
  EXPECT_THROW(prepare_mesh(mesh, "generated"), common::InputError);
}

}  // namespace
}  // namespace engine
