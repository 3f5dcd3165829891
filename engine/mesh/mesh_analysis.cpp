#include "engine/mesh/mesh_analysis.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "engine/geometry/triangle_bins.h"

namespace engine {
namespace {

Vec3 to_vec3(const TriMesh::Point& p) { return {p[0], p[1], p[2]}; }

// Is the point `p` strictly below some other face (a vertical ray up from p hits it)?
bool covered_from_above(const LargeArray<DropTriangle>& triangles, const TriangleBins& bins, Vec3 p,
                        std::size_t self, double tolerance_mm) {
  for (const std::uint32_t index : bins.candidates(p.x, p.y)) {
    const DropTriangle& t = triangles[index];
    if (t.z_max <= p.z + tolerance_mm) break;  // sorted by falling top height
    if (index == self || p.x < t.x_min || p.x > t.x_max || p.y < t.y_min || p.y > t.y_max) continue;
    const Vec3 a = t.v[0], b = t.v[1], c = t.v[2];
    const double det = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
    if (std::abs(det) < 1e-300) continue;
    const double l1 = ((p.x - a.x) * (c.y - a.y) - (c.x - a.x) * (p.y - a.y)) / det;
    const double l2 = ((b.x - a.x) * (p.y - a.y) - (p.x - a.x) * (b.y - a.y)) / det;
    // Strictly inside: a wall below a face's rim (a box side under its top edge) stays reachable.
    constexpr double kRim = 1e-9;
    if (l1 <= kRim || l2 <= kRim || l1 + l2 >= 1 - kRim) continue;
    const double z = a.z + l1 * (b.z - a.z) + l2 * (c.z - a.z);
    if (z > p.z + tolerance_mm) return true;
  }
  return false;
}

}  // namespace

std::vector<int> face_components(const TriMesh& mesh, int& count) {
  std::vector<int> component(mesh.n_faces(), -1);
  std::vector<TriMesh::FaceHandle> stack;
  count = 0;
  for (const auto seed : mesh.faces()) {  // skips deleted faces
    if (component[static_cast<std::size_t>(seed.idx())] >= 0) continue;
    component[static_cast<std::size_t>(seed.idx())] = count;
    stack.assign(1, seed);
    while (!stack.empty()) {
      const auto face = stack.back();
      stack.pop_back();
      for (const auto other : mesh.ff_range(face)) {
        int& slot = component[static_cast<std::size_t>(other.idx())];
        if (slot >= 0) continue;
        slot = count;
        stack.push_back(other);
      }
    }
    ++count;
  }
  return component;
}

std::vector<std::vector<TriMesh::VertexHandle>> boundary_loops(const TriMesh& mesh) {
  std::vector<std::vector<TriMesh::VertexHandle>> loops;
  std::vector<char> seen(mesh.n_halfedges(), 0);
  for (const auto start : mesh.halfedges()) {
    if (!mesh.is_boundary(start) || seen[static_cast<std::size_t>(start.idx())]) continue;
    // The boundary half-edge runs against the face beside it; walk it backwards so the face is on the left.
    std::vector<TriMesh::VertexHandle> loop;
    auto h = start;
    // Bounded walk: a consistent kernel closes every loop within n_halfedges steps.
    for (std::size_t steps = 0; steps <= mesh.n_halfedges() && !seen[static_cast<std::size_t>(h.idx())]; ++steps) {
      seen[static_cast<std::size_t>(h.idx())] = 1;
      loop.push_back(mesh.from_vertex_handle(h));
      h = mesh.next_halfedge_handle(h);
    }
    std::reverse(loop.begin(), loop.end());
    loops.push_back(std::move(loop));
  }
  return loops;
}

MeshAnalysis analyse_mesh(const TriMesh& mesh) {
  MeshAnalysis analysis;
  int components = 0;
  face_components(mesh, components);
  analysis.components = components;
  analysis.boundary_loops = static_cast<std::int64_t>(boundary_loops(mesh).size());
  for (const auto vertex : mesh.vertices()) {
    if (mesh.is_isolated(vertex) || mesh.is_manifold(vertex)) continue;
    if (analysis.non_manifold_vertices++ == 0) analysis.first_non_manifold_vertex_mm = to_vec3(mesh.point(vertex));
  }

  LargeArray<DropTriangle> triangles;
  triangles.reserve(mesh.n_faces());
  constexpr double inf = std::numeric_limits<double>::infinity();
  Vec3 lo{inf, inf, inf}, hi{-inf, -inf, -inf};
  for (const auto face : mesh.faces()) {
    Vec3 v[3];
    int k = 0;
    for (const auto vertex : mesh.fv_range(face)) v[k++] = to_vec3(mesh.point(vertex));
    triangles.push_back(make_drop_triangle(v[0], v[1], v[2], face.idx()));
    for (const Vec3& p : v) {
      lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
      hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    }
  }
  const TriangleBins bins(triangles, 0);
  const double tolerance_mm = 1e-9 * (1 + (triangles.empty() ? 0 : distance(lo, hi)));
  for (const auto face : mesh.faces()) {
    const auto i = static_cast<std::size_t>(face.idx());
    const DropTriangle& t = triangles[i];
    const Vec3 centroid = (t.v[0] + t.v[1] + t.v[2]) * (1.0 / 3);
    const bool down = mesh.normal(face)[2] < -1e-9;
    const bool under = !down && covered_from_above(triangles, bins, centroid, i, tolerance_mm);
    if (down) ++analysis.faces_facing_down;
    if (under) ++analysis.faces_under_other_faces;
    if ((down || under) && analysis.faces_facing_down + analysis.faces_under_other_faces == 1)
      analysis.first_hidden_face_mm = centroid;
  }
  return analysis;
}

}  // namespace engine
