#include "engine/core/face_vertices.h"

#include "common/parallel_for.h"

namespace engine {

LargeBuffer<FaceVertices> face_vertices(const TriMesh& mesh) {
  LargeBuffer<FaceVertices> faces(mesh.n_faces());
  common::parallel_for(
      faces.size(),
      [&](std::size_t f, unsigned) {
        faces[f].live = triangle_corners(mesh, TriMesh::FaceHandle(static_cast<int>(f)), faces[f].corner);
      },
      4096);
  return faces;
}

}  // namespace engine
