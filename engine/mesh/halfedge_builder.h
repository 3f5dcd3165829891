#pragma once
// The half-edge mesh of a manifold, oriented soup built all at once, on every core, instead of by OpenMesh's
// add_face one triangle at a time (most of a million-face load on one core).
//
// The result is the mesh add_face gives, handle for handle, when the soup is a manifold surface: every edge
// used by one triangle, or by two running it in opposite directions, and the triangles round every vertex one
// fan (a disc, or a half-disc on the boundary). add_face numbers an edge when the first triangle that names
// it is added (its half-edge 0 running as that triangle does) and gives each vertex, in the end, its boundary
// half-edge (the only one) or, inside, the one leaving it in its last triangle: the fan's last gap is closed
// there, and the gap's boundary half-edge is the vertex's until then.
#include "engine/core/tri_mesh.h"
#include "engine/mesh/triangle_soup.h"

namespace engine {

/// Builds `soup` into `mesh` (empty) and returns true if the soup is manifold and oriented as above; else
/// returns false and leaves `mesh` empty (add_face must split such a soup's faces apart). Face i is triangle
/// i; normals are not computed. O(triangles), on every core.
bool build_manifold_mesh(const TriangleSoup& soup, TriMesh& mesh);

}  // namespace engine
