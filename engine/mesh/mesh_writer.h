#pragma once
// Writing a TriMesh for data files and exports, atomically (common::write_file_atomically).
#include <filesystem>

#include "engine/core/tri_mesh.h"

namespace engine {

/// Writes `mesh` to `path`: .stl = binary STL (float32, facet normals from the vertex order), .ply = ASCII
/// PLY (double precision, shared vertices), .obj = OBJ. Throws InputError for another extension and
/// RuntimeError when the file cannot be written. Deleted faces/vertices are skipped.
void write_mesh(const TriMesh& mesh, const std::filesystem::path& path);

}  // namespace engine
