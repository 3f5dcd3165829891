#pragma once
// Facts about an assembled mesh the report needs: edge-connected components, boundary loops,
// non-manifold vertices, and faces a 3-axis cutter coming from +Z cannot reach.
#include <array>
#include <cstdint>
#include <vector>

#include "engine/core/large_array.h"
#include "engine/core/vec3.h"
#include "engine/core/tri_mesh.h"
#include "engine/mesh/triangle_soup.h"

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

/// Each face's corners (in the mesh's own corner order) and whether it is live, indexed by face.
struct FaceCornerTable {
  LargeArray<std::array<Vec3, 3>> corners_mm;
  std::vector<char> live;  // 0: a deleted face (coincident zero corners)
};
FaceCornerTable face_corners(const TriMesh& mesh);
/// The same from the soup a mesh is assembled from: face i of assemble_mesh's mesh is triangle i, with its
/// corners in the same order (OpenMesh lists a new face's vertices as add_face was given them).
FaceCornerTable face_corners(const TriangleSoup& soup);

/// 1 where another face lies strictly above a live face's centroid (a vertical ray up from it meets one, within
/// 1e-9 of the mesh's size). Faces facing clearly down (cross product leaning down by more than 1e-6 of its
/// length) are not tested and get 0. Needs no mesh, so the load runs it beside the assembly. O(faces) with one
/// ray per face, on every core.
std::vector<char> faces_covered_from_above(const FaceCornerTable& faces);

/// Analyses `mesh` (face normals must be up to date). `covered`: faces_covered_from_above of its faces if the
/// caller has it, else it is computed here. O(faces) plus one vertical ray per face.
MeshAnalysis analyse_mesh(const TriMesh& mesh, const std::vector<char>* covered = nullptr);

}  // namespace engine
