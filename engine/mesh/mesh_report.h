#pragma once
// What loading a mesh found and did: the numbers a machinist sees before a job (and the warnings logged).
// MeshLoadOptions sets the tolerances; LoadedMesh is the cleaned design mesh with its report.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "engine/core/vec3.h"
#include "engine/core/tri_mesh.h"

namespace engine {

struct MeshLoadOptions {
  /// Vertices closer than this fraction of the bounding-box diagonal are welded into one.
  double weld_tolerance_relative = 1e-7;
  /// Log each warning through spdlog as it is found (tests may turn it off; report.warnings is always filled).
  bool log_warnings = true;
  /// Most vertices a mesh may have (machine profile [job] vertex_limit; 0 = no limit): InputError beyond it,
  /// from a binary STL's header count before reading, and from the vertex count after welding.
  std::size_t vertex_limit = 0;
};

struct MeshReport {
  std::int64_t triangles_in = 0;                // faces read (polygons count as their fan triangles)
  std::int64_t triangles_kept = 0;              // faces in the loaded mesh
  std::int64_t vertices = 0;                    // vertices in the loaded mesh
  std::int64_t welded_vertices = 0;             // input vertices merged into another one
  double weld_tolerance_mm = 0;                 // absolute weld distance used
  std::int64_t degenerate_dropped = 0;          // zero-area or repeated-vertex triangles removed
  std::int64_t non_manifold_edges = 0;          // edges shared by more than two triangles (split apart)
  std::int64_t non_manifold_vertices = 0;       // vertices whose faces form more than one fan (reported)
  std::int64_t faces_flipped = 0;               // faces reversed to orient consistently, normals up on average
  std::int64_t components = 0;                  // edge-connected areas of the surface
  std::int64_t boundary_loops = 0;              // closed chains of boundary edges (outer rims and holes)
  std::int64_t faces_not_visible_from_top = 0;  // facing down, or under another face: 3-axis cannot reach
  Vec3 bbox_min_mm;
  Vec3 bbox_max_mm;
  std::vector<std::string> warnings;  // one line each: what, how many, one example location
};

struct LoadedMesh {
  TriMesh mesh;  // welded, cleaned, consistently oriented, face and vertex normals updated, mm
  MeshReport report;
};

}  // namespace engine
