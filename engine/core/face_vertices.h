#pragma once
// Every face's three corner vertices at once, for a stage that prepares one record per triangle on every core.
#include "engine/core/large_array.h"
#include "engine/core/tri_mesh.h"

namespace engine {

struct FaceVertices {
  int corner[3];  // vertex indices, in the face's order (unset when not live)
  bool live;      // false for a deleted face or one that is not a triangle
};

/// faces[f] for every face index f of `mesh` (deleted ones included, marked not live), found on every core.
LargeBuffer<FaceVertices> face_vertices(const TriMesh& mesh);

}  // namespace engine
