#include "engine/mesh/binary_stl_reader.h"

#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include <OpenMesh/Core/IO/MeshIO.hh>

#include "engine/mesh/soup_importer.h"
#include "support/temp_dir.h"

namespace engine {
namespace {

// A binary STL of the given triangles (9 floats each), normals zero.
std::string binary_stl(const std::vector<std::array<float, 9>>& triangles) {
  std::string bytes(84 + 50 * triangles.size(), '\0');
  const auto count = static_cast<std::uint32_t>(triangles.size());
  std::memcpy(bytes.data() + 80, &count, 4);
  for (std::size_t t = 0; t < triangles.size(); ++t)
    std::memcpy(bytes.data() + 84 + 50 * t + 12, triangles[t].data(), 36);
  return bytes;
}

// The soup OpenMesh's own STL reader makes of the same file: the reference the direct reader must match.
TriangleSoup openmesh_soup(const std::filesystem::path& path) {
  SoupImporter importer;
  OpenMesh::IO::Options options = OpenMesh::IO::Options::Binary;
  EXPECT_TRUE(OpenMesh::IO::IOManager().read(path.string(), importer, options));
  return std::move(importer.soup());
}

TEST(BinaryStlReader, MergesEqualCornersInFirstAppearanceOrderLikeOpenMesh) {
  const float z = -0.0f;  // the same point as +0
  const std::vector<std::array<float, 9>> triangles = {
      {0, 0, 0, 1, 0, 0, 1, 1, 0},                                  //
      {0, 0, z, 1, 1, 0, 0, 1, 0},                                  // shares (0,0,0) (as -0) and (1,1,0)
      {2, 2, 2, 2, 2, 2, 3, 3, 3},                                  // two equal corners: skipped, its points still made
      {1, 0, 0, 2, 0, 0, 1, 1, 0.5f}, {1, 0, 0, 1, 0, 0, 1, 0, 0},  // all three equal: skipped
  };
  test_support::TempDir dir;
  const auto path = dir.write("soup.stl", binary_stl(triangles));
  const std::string bytes = binary_stl(triangles);
  TriangleSoup soup;
  EXPECT_EQ(read_binary_stl(bytes, path.string(), soup), 2);
  ASSERT_EQ(soup.triangles.size(), 3u);
  EXPECT_EQ(soup.points_mm.size(), 8u);  // (0,0,0) (1,0,0) (1,1,0) (0,1,0) (2,2,2) (3,3,3) (2,0,0) (1,1,.5)
  EXPECT_EQ(soup.triangles[1][0], 0);    // -0 merged with +0
  EXPECT_EQ(soup.triangles[1][1], 2);

  const TriangleSoup reference = openmesh_soup(path);
  ASSERT_EQ(reference.points_mm.size(), soup.points_mm.size());
  for (std::size_t i = 0; i < soup.points_mm.size(); ++i) {
    EXPECT_EQ(reference.points_mm[i].x, soup.points_mm[i].x) << i;
    EXPECT_EQ(reference.points_mm[i].y, soup.points_mm[i].y) << i;
    EXPECT_EQ(reference.points_mm[i].z, soup.points_mm[i].z) << i;
  }
  ASSERT_EQ(reference.triangles.size(), soup.triangles.size());
  for (std::size_t t = 0; t < soup.triangles.size(); ++t) EXPECT_EQ(reference.triangles[t], soup.triangles[t]) << t;
}

TEST(BinaryStlReader, ManyTrianglesAgreeWithOpenMesh) {
  // A 60 x 60 grid written triangle by triangle (every corner repeated), enough to grow the corner table.
  std::vector<std::array<float, 9>> triangles;
  for (int j = 0; j < 60; ++j)
    for (int i = 0; i < 60; ++i) {
      const float x = static_cast<float>(i) * 0.7f, y = static_cast<float>(j) * 0.3f;
      const float h = 0.01f * static_cast<float>(i * j % 7);
      triangles.push_back({x, y, h, x + 0.7f, y, h, x + 0.7f, y + 0.3f, h});
      triangles.push_back({x, y, h, x + 0.7f, y + 0.3f, h, x, y + 0.3f, h});
    }
  test_support::TempDir dir;
  const std::string bytes = binary_stl(triangles);
  const auto path = dir.write("grid.stl", bytes);
  TriangleSoup soup;
  EXPECT_EQ(read_binary_stl(bytes, path.string(), soup), 0);
  const TriangleSoup reference = openmesh_soup(path);
  ASSERT_EQ(reference.points_mm.size(), soup.points_mm.size());
  ASSERT_EQ(reference.triangles.size(), soup.triangles.size());
  EXPECT_LT(soup.points_mm.size(), 3 * triangles.size());
  for (std::size_t t = 0; t < soup.triangles.size(); ++t) ASSERT_EQ(reference.triangles[t], soup.triangles[t]) << t;
  for (std::size_t i = 0; i < soup.points_mm.size(); ++i) ASSERT_EQ(reference.points_mm[i].x, soup.points_mm[i].x) << i;
}

}  // namespace
}  // namespace engine
