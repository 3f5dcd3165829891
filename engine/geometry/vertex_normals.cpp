#include "engine/geometry/vertex_normals.h"

#include <algorithm>
#include <cmath>

namespace engine {

namespace {

// Interior angle between unit-free vectors u and v, robust near 0 and pi (atan2 instead of acos).
double angle_between(const OpenMesh::Vec3d& u, const OpenMesh::Vec3d& v) {
  return std::atan2(OpenMesh::cross(u, v).norm(), OpenMesh::dot(u, v));
}

}  // namespace

std::vector<OpenMesh::Vec3d> angle_weighted_normals(const TriMesh& mesh) {
  std::vector<OpenMesh::Vec3d> normals(mesh.n_vertices(), OpenMesh::Vec3d(0, 0, 0));
  for (const auto face : mesh.faces()) {
    int corner_count = 0;
    TriMesh::VertexHandle corner[3];
    for (const auto vertex : mesh.fv_range(face)) {
      if (corner_count < 3) corner[corner_count] = vertex;
      ++corner_count;
    }
    if (corner_count != 3) continue;
    const OpenMesh::Vec3d p[3] = {mesh.point(corner[0]), mesh.point(corner[1]), mesh.point(corner[2])};
    OpenMesh::Vec3d face_normal = OpenMesh::cross(p[1] - p[0], p[2] - p[0]);
    const double twice_area = face_normal.norm();
    if (!(twice_area > 0)) continue;
    face_normal /= twice_area;
    for (int k = 0; k < 3; ++k) {
      const double angle = angle_between(p[(k + 1) % 3] - p[k], p[(k + 2) % 3] - p[k]);
      normals[corner[k].idx()] += angle * face_normal;
    }
  }
  for (auto& normal : normals) {
    const double length = normal.norm();
    normal = length > 0 ? normal / length : OpenMesh::Vec3d(0, 0, 1);
  }
  return normals;
}

}  // namespace engine
