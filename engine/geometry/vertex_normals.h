#pragma once
// Angle-weighted vertex normals (Thuermer & Wuethrich): each incident face's unit normal weighted by the face's
// interior angle at the vertex. Unlike area weighting this does not depend on how a region is triangulated,
// which matters for long-thin CAD triangles.
#include <vector>

#include "engine/core/tri_mesh.h"

namespace engine {

/// Unit normals indexed by vertex index. Degenerate faces (zero area) contribute nothing; a vertex with no
/// usable face gets +Z (a 3-axis job cuts from above). Faces must be oriented towards +Z on average.
std::vector<OpenMesh::Vec3d> angle_weighted_normals(const TriMesh& mesh);

}  // namespace engine
