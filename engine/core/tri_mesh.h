#pragma once
// TriMesh: the one mesh type of the engine (OpenMesh array kernel, double precision, mm).
// The design mesh and the offset (cutter-location) mesh are both TriMesh; which one a function takes is
// said by its parameter name (design_mesh / offset_mesh).
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include "engine/core/vec3.h"

namespace engine {

struct MeshTraits : public OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
  VertexAttributes(OpenMesh::Attributes::Normal | OpenMesh::Attributes::Status);
  FaceAttributes(OpenMesh::Attributes::Normal | OpenMesh::Attributes::Status);
  EdgeAttributes(OpenMesh::Attributes::Status);
  HalfedgeAttributes(OpenMesh::Attributes::PrevHalfedge);
};

using TriMesh = OpenMesh::TriMesh_ArrayKernelT<MeshTraits>;

/// The engine's Vec3 of a mesh point (the same three doubles).
inline Vec3 to_vec3(const TriMesh::Point& p) { return {p[0], p[1], p[2]}; }

/// The vertex indices of `face` in OpenMesh's order (from its halfedge); false for a deleted face or one that is
/// not a triangle (the corner array is then unspecified).
inline bool triangle_corners(const TriMesh& mesh, TriMesh::FaceHandle face, int (&corner)[3]) {
  if (mesh.has_face_status() && mesh.status(face).deleted()) return false;
  int count = 0;
  for (const auto vertex : mesh.fv_range(face)) {
    if (count < 3) corner[count] = vertex.idx();
    ++count;
  }
  return count == 3;
}

}  // namespace engine
