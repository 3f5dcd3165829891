#include "engine/subdivide/coarsen.h"

#include <algorithm>
#include <cmath>

namespace engine {

namespace {

using VertexHandle = TriMesh::VertexHandle;
using HalfedgeHandle = TriMesh::HalfedgeHandle;

class Collapser {
 public:
  Collapser(TriMesh& mesh, TriangleList& list, const CoarsenOptions& options)
      : mesh_(mesh), list_(list), options_(options),
        min_normal_dot_(std::cos(options.max_normal_change_deg * M_PI / 180)) {}

  // Collapses h (from v into u) when every rule of coarsen.h allows it.
  bool try_collapse(HalfedgeHandle h) {
    const VertexHandle v = mesh_.from_vertex_handle(h), u = mesh_.to_vertex_handle(h);
    const auto iv = static_cast<std::uint32_t>(v.idx()), iu = static_cast<std::uint32_t>(u.idx());
    if (edge_over_interval(list_, iu, iv) >= options_.short_edge_ratio) return false;
    if (mesh_.is_boundary(v) && !boundary_move_ok(h)) return false;
    const double new_interval = std::min(list_.interval_mm[iu], list_.interval_mm[iv]);
    if (!ring_edges_ok(v, u, new_interval) || !faces_ok(v, u)) return false;
    if (!mesh_.is_collapse_ok(h)) return false;
    mesh_.collapse(h);
    if (list_.interval_mm[iv] < list_.interval_mm[iu]) {
      list_.interval_mm[iu] = list_.interval_mm[iv];
      list_.curvature_radius_mm[iu] = list_.curvature_radius_mm[iv];
    }
    list_.concave_unreachable[iu] |= list_.concave_unreachable[iv];
    return true;
  }

 private:
  double ratio_with(std::uint32_t u, std::uint32_t w, double interval_u) const {
    const double interval = std::min(interval_u, list_.interval_mm[w]);
    const double contact = (list_.contacts[u] - list_.contacts[w]).norm();
    const double cl = (list_.cl_points[u] - list_.cl_points[w]).norm();
    return std::max(contact, cl) / interval;
  }

  bool ring_edges_ok(VertexHandle v, VertexHandle u, double new_interval) const {
    const auto iu = static_cast<std::uint32_t>(u.idx());
    for (const auto w : mesh_.vv_range(v)) {
      if (w == u) continue;
      if (ratio_with(iu, static_cast<std::uint32_t>(w.idx()), new_interval) > options_.target_ratio) return false;
    }
    if (new_interval < list_.interval_mm[iu]) {  // u's own edges are measured against a smaller interval now
      for (const auto w : mesh_.vv_range(u)) {
        const auto iw = static_cast<std::uint32_t>(w.idx());
        const double after = ratio_with(iu, iw, new_interval);
        if (after > options_.target_ratio && after > ratio_with(iu, iw, list_.interval_mm[iu])) return false;
      }
    }
    return true;
  }

  // Faces round v that survive keep their orientation within the allowed turn when v moves onto u.
  bool faces_ok(VertexHandle v, VertexHandle u) const {
    const OpenMesh::Vec3d target = mesh_.point(u);
    for (const auto face : mesh_.vf_range(v)) {
      OpenMesh::Vec3d before[3], after[3];
      int k = 0;
      bool has_u = false;
      for (const auto corner : mesh_.fv_range(face)) {
        if (k >= 3) break;
        has_u = has_u || corner == u;
        before[k] = mesh_.point(corner);
        after[k] = corner == v ? target : before[k];
        ++k;
      }
      if (has_u || k != 3) continue;  // removed by the collapse
      const OpenMesh::Vec3d n0 = OpenMesh::cross(before[1] - before[0], before[2] - before[0]);
      const OpenMesh::Vec3d n1 = OpenMesh::cross(after[1] - after[0], after[2] - after[0]);
      const double l0 = n0.norm(), l1 = n1.norm();
      if (!(l1 > 1e-12 * (1 + l0))) return false;
      if (l0 > 0 && OpenMesh::dot(n0, n1) < min_normal_dot_ * l0 * l1) return false;
    }
    return true;
  }

  // v on the boundary may only slide along a boundary edge, and only when the outline barely changes.
  bool boundary_move_ok(HalfedgeHandle h) const {
    if (!mesh_.is_boundary(mesh_.edge_handle(h))) return false;
    const VertexHandle v = mesh_.from_vertex_handle(h), u = mesh_.to_vertex_handle(h);
    // The other boundary neighbour of v: across the boundary halfedge that does not lead to u.
    VertexHandle other;
    int boundary_neighbours = 0;
    for (const auto out : mesh_.voh_range(v)) {
      if (!mesh_.is_boundary(mesh_.edge_handle(out))) continue;
      ++boundary_neighbours;
      if (mesh_.to_vertex_handle(out) != u) other = mesh_.to_vertex_handle(out);
    }
    if (boundary_neighbours != 2 || !other.is_valid()) return false;
    const OpenMesh::Vec3d a = mesh_.point(other), b = mesh_.point(u), p = mesh_.point(v);
    const OpenMesh::Vec3d ab = b - a;
    const double length_sq = ab.sqrnorm();
    if (!(length_sq > 0)) return false;
    const double t = std::clamp(OpenMesh::dot(p - a, ab) / length_sq, 0.0, 1.0);
    return (p - (a + t * ab)).norm() <= options_.boundary_tolerance_mm;
  }

  TriMesh& mesh_;
  TriangleList& list_;
  const CoarsenOptions& options_;
  double min_normal_dot_;
};

// Renumbers the surviving vertices and keeps the surviving triangles in their order.
std::size_t rebuild_list(const TriMesh& mesh, TriangleList& list) {
  TriangleList out;
  std::vector<std::uint32_t> new_index(list.vertex_count(), 0xffffffffu);
  for (const auto face : mesh.faces()) {
    std::array<std::uint32_t, 3> triangle{};
    int k = 0;
    for (const auto corner : mesh.fv_range(face)) {
      if (k >= 3) break;
      const auto old_index = static_cast<std::uint32_t>(corner.idx());
      if (new_index[old_index] == 0xffffffffu) {
        new_index[old_index] = out.add_vertex(list.cl_points[old_index], list.contacts[old_index],
                                              list.interval_mm[old_index], list.curvature_radius_mm[old_index],
                                              list.concave_unreachable[old_index] != 0);
      }
      triangle[k++] = new_index[old_index];
    }
    if (k == 3) out.triangles.push_back(triangle);
  }
  const std::size_t removed = list.vertex_count() - out.vertex_count();
  list = std::move(out);
  return removed;
}

}  // namespace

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
  Collapser collapser(mesh, list, options);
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
