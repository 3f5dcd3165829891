#pragma once
// Building the TriMesh from a cleaned, oriented soup. A manifold soup is built all at once on every core
// (halfedge_builder.h: the mesh add_face would give); any other goes through OpenMesh's add_face, and a face
// the half-edge kernel refuses (a third face on an edge, a fan that would make a vertex complex) is added on
// its own copies of its corners: the non-manifold edge or vertex is split apart there, and the surface stays
// complete.
#include <cstdint>

#include "engine/core/tri_mesh.h"
#include "engine/mesh/triangle_soup.h"

namespace engine {

struct AssembledMesh {
  TriMesh mesh;                      // face and vertex normals updated
  std::int64_t faces_split_off = 0;  // faces added on copied corners
};

/// Builds the mesh; face i of the result is soup triangle i.
AssembledMesh assemble_mesh(const TriangleSoup& soup);

/// The same into `mesh` (which must be empty), returning the faces split off. OpenMesh's meshes have no move
/// assignment, so moving an AssembledMesh's mesh elsewhere copies every property (0.3 s at 1M faces).
std::int64_t assemble_mesh_into(const TriangleSoup& soup, TriMesh& mesh);

/// Face normals, then vertex normals (the normalised sum of the faces' normals around each vertex), as
/// OpenMesh's update_face_normals and update_vertex_normals compute them, on every core.
void update_normals(TriMesh& mesh);

/// The mesh's faces as a soup (deleted faces skipped), for re-preparing an in-memory mesh.
TriangleSoup soup_from_mesh(const TriMesh& mesh);

}  // namespace engine
