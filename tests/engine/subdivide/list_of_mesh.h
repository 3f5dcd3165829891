#pragma once
// Test helper: a TriangleList with a mesh's triangles (face order) and, per vertex, what `sample` says of its
// point (CL point, contact, interval...). Shared by the subdivide suites.
#include <array>
#include <cstdint>

#include "engine/core/tri_mesh.h"
#include "engine/subdivide/triangle_list.h"

namespace engine_test {

/// sample(list, point) must add exactly one vertex for `point`.
template <class Sample>
engine::TriangleList list_of_mesh(const engine::TriMesh& mesh, Sample&& sample) {
  engine::TriangleList list;
  for (const auto v : mesh.vertices()) sample(list, mesh.point(v));
  for (const auto f : mesh.faces()) {
    std::array<std::uint32_t, 3> t{};
    int k = 0;
    for (const auto v : mesh.fv_range(f)) t[k++] = static_cast<std::uint32_t>(v.idx());
    list.triangles.push_back(t);
  }
  return list;
}

/// Flat attributes: contact = CL point, one interval everywhere, a flat radius.
inline engine::TriangleList list_of_mesh(const engine::TriMesh& mesh, double interval_mm) {
  return list_of_mesh(mesh, [interval_mm](engine::TriangleList& list, const OpenMesh::Vec3d& p) {
    list.add_vertex(p, p, interval_mm, 1e9, false);
  });
}

}  // namespace engine_test
