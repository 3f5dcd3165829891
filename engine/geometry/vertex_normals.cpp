#include "engine/geometry/vertex_normals.h"

#include <algorithm>
#include <cmath>

#include "common/parallel_for.h"

namespace engine {

namespace {

// Interior angle between unit-free vectors u and v, robust near 0 and pi (atan2 instead of acos).
double angle_between(const OpenMesh::Vec3d& u, const OpenMesh::Vec3d& v) {
  return std::atan2(OpenMesh::cross(u, v).norm(), OpenMesh::dot(u, v));
}

// One face's share: its unit normal and its interior angle at each corner (valid: a triangle with area).
struct FaceShare {
  int corner[3] = {0, 0, 0};
  double angle[3] = {0, 0, 0};
  OpenMesh::Vec3d normal{0, 0, 0};
  bool valid = false;
};

FaceShare face_share(const TriMesh& mesh, TriMesh::FaceHandle face) {
  FaceShare share;
  if (!triangle_corners(mesh, face, share.corner)) return share;
  OpenMesh::Vec3d p[3];
  for (int k = 0; k < 3; ++k) p[k] = mesh.point(TriMesh::VertexHandle(share.corner[k]));
  OpenMesh::Vec3d face_normal = OpenMesh::cross(p[1] - p[0], p[2] - p[0]);
  const double twice_area = face_normal.norm();
  if (!(twice_area > 0)) return share;
  share.normal = face_normal / twice_area;
  for (int k = 0; k < 3; ++k) share.angle[k] = angle_between(p[(k + 1) % 3] - p[k], p[(k + 2) % 3] - p[k]);
  share.valid = true;
  return share;
}

}  // namespace

std::vector<OpenMesh::Vec3d> angle_weighted_normals(const TriMesh& mesh) {
  std::vector<OpenMesh::Vec3d> normals(mesh.n_vertices(), OpenMesh::Vec3d(0, 0, 0));
  // The shares are computed on every core and added in face order: the same sums on any thread count.
  common::parallel_compute_ordered_apply<FaceShare>(
      mesh.n_faces(), [&](std::size_t f) { return face_share(mesh, TriMesh::FaceHandle(static_cast<int>(f))); },
      [&](std::size_t, const FaceShare& share) {
        if (!share.valid) return;
        for (int k = 0; k < 3; ++k) normals[share.corner[k]] += share.angle[k] * share.normal;
      });
  for (auto& normal : normals) {
    const double length = normal.norm();
    normal = length > 0 ? normal / length : OpenMesh::Vec3d(0, 0, 1);
  }
  return normals;
}

}  // namespace engine
