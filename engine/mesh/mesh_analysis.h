#pragma once
// Facts about an assembled mesh the report needs: edge-connected components, boundary loops,
// non-manifold vertices, and faces a 3-axis cutter coming from +Z cannot reach.
#include <cstdint>
#include <vector>

#include "engine/core/vec3.h"
#include "engine/core/tri_mesh.h"

namespace engine {

struct MeshAnalysis {
  std::int64_t components = 0;
  std::int64_t boundary_loops = 0;
  std::int64_t non_manifold_vertices = 0;  // vertices with more than one face fan
  Vec3 first_non_manifold_vertex_mm;
  std::int64_t faces_facing_down = 0;        // n.z < -1e-9: the face looks away from the spindle
  std::int64_t faces_under_other_faces = 0;  // facing up, but another face lies above its centroid
  Vec3 first_hidden_face_mm;                 // centroid of the first face of either kind
};

/// Component number (0 .. count-1) of every face, by edge adjacency; deleted faces get -1.
std::vector<int> face_components(const TriMesh& mesh, int& count);

/// Every boundary loop as its vertices in walking order (the mesh's face lies to the left of each step),
/// in the order they are found. On a surface facing +Z an outer rim runs counter-clockwise seen from
/// above (positive signed XY area) and a hole clockwise (negative).
std::vector<std::vector<TriMesh::VertexHandle>> boundary_loops(const TriMesh& mesh);

/// Analyses `mesh` (face normals must be up to date). O(faces) plus one vertical ray per face.
MeshAnalysis analyse_mesh(const TriMesh& mesh);

}  // namespace engine
