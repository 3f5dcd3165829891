#include "engine/subdivide/edge_collapse.h"

#include <algorithm>
#include <cmath>

namespace engine {

using VertexHandle = TriMesh::VertexHandle;
using HalfedgeHandle = TriMesh::HalfedgeHandle;

double edge_measure(const TriangleList& list, std::uint32_t a, std::uint32_t b, double interval_a_mm) {
  const double interval = std::min(interval_a_mm, list.interval_mm[b]);
  const double contact = (list.contacts[a] - list.contacts[b]).norm();
  const double cl = (list.cl_points[a] - list.cl_points[b]).norm();
  return std::max(contact, cl) / interval;
}

EdgeCollapser::EdgeCollapser(TriMesh& mesh, TriangleList& list, const CollapseRules& rules)
    : mesh_(mesh), list_(list), rules_(rules), min_normal_dot_(std::cos(rules.max_normal_change_deg * M_PI / 180)) {}

bool EdgeCollapser::is_short(HalfedgeHandle h) const {
  if (mesh_.status(mesh_.edge_handle(h)).deleted()) return false;
  const auto iv = static_cast<std::uint32_t>(mesh_.from_vertex_handle(h).idx());
  const auto iu = static_cast<std::uint32_t>(mesh_.to_vertex_handle(h).idx());
  return edge_over_interval(list_, iu, iv) < rules_.short_edge_ratio;
}

bool EdgeCollapser::collapse_if_allowed(HalfedgeHandle h) {
  const VertexHandle v = mesh_.from_vertex_handle(h), u = mesh_.to_vertex_handle(h);
  const auto iv = static_cast<std::uint32_t>(v.idx()), iu = static_cast<std::uint32_t>(u.idx());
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

bool EdgeCollapser::ring_edges_ok(VertexHandle v, VertexHandle u, double new_interval) const {
  const auto iu = static_cast<std::uint32_t>(u.idx());
  const auto iv = static_cast<std::uint32_t>(v.idx());
  for (const auto w : mesh_.vv_range(v)) {
    if (w == u) continue;
    const auto iw = static_cast<std::uint32_t>(w.idx());
    const double before = edge_measure(list_, iv, iw, list_.interval_mm[iv]);
    if (edge_measure(list_, iu, iw, new_interval) > allowed_after_collapse(before, rules_.target_ratio)) return false;
  }
  if (new_interval < list_.interval_mm[iu]) {  // u's own edges are measured against a smaller interval now
    for (const auto w : mesh_.vv_range(u)) {
      const auto iw = static_cast<std::uint32_t>(w.idx());
      const double after = edge_measure(list_, iu, iw, new_interval);
      if (after > rules_.target_ratio && after > edge_measure(list_, iu, iw, list_.interval_mm[iu])) return false;
    }
  }
  return true;
}

// Faces round v that survive keep their orientation within the allowed turn when v moves onto u.
bool EdgeCollapser::faces_ok(VertexHandle v, VertexHandle u) const {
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
bool EdgeCollapser::boundary_move_ok(HalfedgeHandle h) const {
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
  return (p - (a + t * ab)).norm() <= rules_.boundary_tolerance_mm;
}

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
        new_index[old_index] =
            out.add_vertex(list.cl_points[old_index], list.contacts[old_index], list.interval_mm[old_index],
                           list.curvature_radius_mm[old_index], list.concave_unreachable[old_index] != 0);
      }
      triangle[k++] = new_index[old_index];
    }
    if (k == 3) out.triangles.push_back(triangle);
  }
  const std::size_t removed = list.vertex_count() - out.vertex_count();
  list = std::move(out);
  return removed;
}

}  // namespace engine
