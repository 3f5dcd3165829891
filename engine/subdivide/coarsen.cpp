#include "engine/subdivide/coarsen.h"

#include "engine/subdivide/edge_collapse.h"

namespace engine {

CoarsenResult coarsen_offset(TriangleList& list, const CoarsenOptions& options, const TriMesh* same_topology) {
  CoarsenResult result;
  TriMesh mesh;
  if (same_topology != nullptr && same_topology->n_vertices() == list.vertex_count() &&
      same_topology->n_faces() == list.triangles.size()) {
    mesh = *same_topology;
    for (const auto v : mesh.vertices()) mesh.set_point(v, list.cl_points[static_cast<std::size_t>(v.idx())]);
  } else if (build_tri_mesh(list, &mesh) > 0) {
    return result;
  }
  const CollapseRules rules{options.short_edge_ratio, options.target_ratio, options.max_normal_change_deg,
                            options.boundary_tolerance_mm};
  EdgeCollapser collapser(mesh, list, rules);
  for (result.passes = 1; result.passes <= options.max_passes; ++result.passes) {
    std::size_t collapsed = 0;
    for (const auto edge : mesh.edges()) {
      if (mesh.status(edge).deleted()) continue;
      for (int side = 0; side < 2; ++side) {
        if (collapser.try_collapse(mesh.halfedge_handle(edge, side))) {
          ++collapsed;
          break;
        }
      }
    }
    if (collapsed == 0) break;
  }
  result.vertices_removed = rebuild_list(mesh, list);
  return result;
}

}  // namespace engine
