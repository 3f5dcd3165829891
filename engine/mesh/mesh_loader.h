#pragma once
// Mesh input: binary STL read directly; ASCII STL, OBJ, PLY and OFF through OpenMesh::IO; then the same preparation for
// files and generated meshes:
//   read soup -> weld (tolerance relative to bbox) -> drop degenerate -> orient consistently, up on average
//   -> build TriMesh (non-manifold edges split) -> components, boundary loops, visibility from +Z -> report.
// Units are kept as in the file (mm).
#include <filesystem>
#include <string>

#include "engine/mesh/mesh_report.h"

namespace engine {

/// Loads and prepares the mesh in `path` (format by extension: .stl .obj .ply .off, any case).
/// Throws common::InputError (one line naming the file) for: a missing or unreadable file, an unknown
/// extension, an empty mesh, a truncated binary STL (triangle count disagrees with the size), non-finite
/// coordinates, no non-degenerate triangle. Warnings go to spdlog and report.warnings.
LoadedMesh load_mesh(const std::filesystem::path& path, const MeshLoadOptions& options = {});

/// Runs the same preparation and validation on an in-memory mesh (generated surfaces, offset exports):
/// its faces are treated as a soup (re-welded, re-oriented). `source_name` names it in messages.
LoadedMesh prepare_mesh(const TriMesh& mesh, const std::string& source_name = "mesh",
                        const MeshLoadOptions& options = {});

}  // namespace engine
