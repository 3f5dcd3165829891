#pragma once
// Reading a mesh file into a triangle soup (binary STL directly, ASCII STL, OBJ, PLY, OFF through OpenMesh::IO), with
// the checks OpenMesh does not make: missing file, unknown extension, truncated binary STL, non-finite
// coordinates, an empty mesh.
#include <cstddef>
#include <cstdint>
#include <filesystem>

#include "engine/mesh/triangle_soup.h"

namespace engine {

struct SoupFile {
  TriangleSoup soup;
  std::int64_t triangles_in = 0;       // triangles the file holds (polygons count as their fan triangles)
  std::int64_t dropped_by_reader = 0;  // degenerate triangles the reader module skipped itself (STL)
  std::int64_t merged_by_reader = 0;   // STL corners OpenMesh's reader merged (identical coordinates)
};

/// Reads `path` (format by extension, any case). Throws common::InputError with one line naming the file:
/// missing/unreadable, unknown extension, unparsable, truncated binary STL, non-finite coordinate, empty, and a
/// binary STL whose header count means more than `vertex_limit` vertices (0 = no limit; checked before reading).
SoupFile read_mesh_file(const std::filesystem::path& path, std::size_t vertex_limit = 0);

}  // namespace engine
