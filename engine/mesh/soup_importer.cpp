#include "engine/mesh/soup_importer.h"

namespace engine {

OpenMesh::VertexHandle SoupImporter::add_vertex(const OpenMesh::Vec3f& point) {
  return add_vertex(OpenMesh::Vec3d(point[0], point[1], point[2]));
}

OpenMesh::VertexHandle SoupImporter::add_vertex(const OpenMesh::Vec3d& point) {
  soup_.points_mm.push_back({point[0], point[1], point[2]});
  return OpenMesh::VertexHandle(static_cast<int>(soup_.points_mm.size() - 1));
}

OpenMesh::VertexHandle SoupImporter::add_vertex() { return add_vertex(OpenMesh::Vec3d(0, 0, 0)); }

void SoupImporter::set_point(OpenMesh::VertexHandle vertex, const OpenMesh::Vec3f& point) {
  const auto index = static_cast<std::size_t>(vertex.idx());
  if (vertex.is_valid() && index < soup_.points_mm.size()) soup_.points_mm[index] = {point[0], point[1], point[2]};
}

OpenMesh::FaceHandle SoupImporter::add_face(const VHandles& indices) {
  ++polygons_;
  const auto count = static_cast<std::int64_t>(soup_.points_mm.size());
  for (const auto& vertex : indices) {
    if (!vertex.is_valid() || vertex.idx() >= count) {
      ++bad_indices_;
      return OpenMesh::FaceHandle(static_cast<int>(polygons_ - 1));
    }
  }
  // Polygons are split as fans from their first corner; fewer than three corners leave a degenerate
  // triangle so it is counted and dropped like any other.
  if (indices.size() < 3) {
    const std::int64_t a = indices.empty() ? -1 : indices.front().idx();
    if (a >= 0) soup_.triangles.push_back({a, a, a});
    return OpenMesh::FaceHandle(static_cast<int>(polygons_ - 1));
  }
  for (std::size_t k = 1; k + 1 < indices.size(); ++k)
    soup_.triangles.push_back({indices[0].idx(), indices[k].idx(), indices[k + 1].idx()});
  return OpenMesh::FaceHandle(static_cast<int>(polygons_ - 1));
}

void SoupImporter::reserve(unsigned int vertices, unsigned int, unsigned int faces) {
  soup_.points_mm.reserve(vertices);
  soup_.triangles.reserve(faces);
}

}  // namespace engine
