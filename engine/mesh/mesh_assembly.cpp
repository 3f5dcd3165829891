#include "engine/mesh/mesh_assembly.h"

#include <OpenMesh/Core/System/omstream.hh>

#include "common/parallel_for.h"
#include "engine/mesh/halfedge_builder.h"

namespace engine {

AssembledMesh assemble_mesh(const TriangleSoup& soup) {
  AssembledMesh result;
  result.faces_split_off = assemble_mesh_into(soup, result.mesh);
  return result;
}

std::int64_t assemble_mesh_into(const TriangleSoup& soup, TriMesh& mesh) {
  if (build_manifold_mesh(soup, mesh)) {  // the same mesh as below, on every core
    update_normals(mesh);
    return 0;
  }
  std::int64_t faces_split_off = 0;
  // Edges: at most three a face (faces split off); reserved memory that is never used is never touched. Too
  // small a reserve (an open surface has a little over 3/2 edges a face) reallocated the edge array mid-way.
  mesh.reserve(soup.points_mm.size(), soup.triangles.size() * 3, soup.triangles.size());
  for (const Vec3& p : soup.points_mm) mesh.add_vertex({p.x, p.y, p.z});
  // OpenMesh prints "complex edge" for each refused face; the loader reports them as one warning instead.
  const bool was_enabled = ::omerr().is_enabled();
  ::omerr().disable();
  for (const auto& triangle : soup.triangles) {
    TriMesh::VertexHandle corner[3];
    for (int k = 0; k < 3; ++k) corner[k] = TriMesh::VertexHandle(static_cast<int>(triangle[k]));
    // OpenMesh reports a refused face on its own log stream and returns an invalid handle.
    if (mesh.add_face(corner[0], corner[1], corner[2]).is_valid()) continue;
    for (auto& vertex : corner) {
      const TriMesh::Point copy = mesh.point(vertex);  // add_vertex may reallocate the point array
      vertex = mesh.add_vertex(copy);
    }
    mesh.add_face(corner[0], corner[1], corner[2]);
    ++faces_split_off;
  }
  if (was_enabled) ::omerr().enable();
  update_normals(mesh);
  return faces_split_off;
}

void update_normals(TriMesh& mesh) {
  // OpenMesh's update_face_normals and update_vertex_normals, on every core: each element's normal is written
  // only by its own index, from its neighbours' (read-only) values, so the result does not depend on the split.
  common::parallel_for(mesh.n_faces(), [&](std::size_t i, unsigned) {
    const TriMesh::FaceHandle face(static_cast<int>(i));
    if (mesh.has_face_status() && mesh.status(face).deleted()) return;
    mesh.set_normal(face, mesh.calc_face_normal(face));
  });
  common::parallel_for(mesh.n_vertices(), [&](std::size_t i, unsigned) {
    const TriMesh::VertexHandle vertex(static_cast<int>(i));
    mesh.set_normal(vertex, mesh.calc_vertex_normal(vertex));
  });
}

TriangleSoup soup_from_mesh(const TriMesh& mesh) {
  TriangleSoup soup;
  soup.points_mm.reserve(mesh.n_vertices());
  for (const auto vertex : mesh.vertices()) {
    const auto& p = mesh.point(vertex);
    soup.points_mm.push_back({p[0], p[1], p[2]});
  }
  soup.triangles.reserve(mesh.n_faces());
  for (const auto face : mesh.faces()) {
    if (mesh.has_face_status() && mesh.status(face).deleted()) continue;
    std::array<std::int64_t, 3> triangle{};
    int k = 0;
    for (const auto vertex : mesh.fv_range(face)) {
      if (k < 3) triangle[k] = vertex.idx();
      ++k;
    }
    if (k == 3) soup.triangles.push_back(triangle);
  }
  return soup;
}

}  // namespace engine
