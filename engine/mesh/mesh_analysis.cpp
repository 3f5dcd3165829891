#include "engine/mesh/mesh_analysis.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <array>
#include <vector>

#include <tbb/task_group.h>

#include "common/parallel_for.h"
#include "engine/geometry/triangle_bins.h"
#include "engine/geometry/xy_barycentric.h"
#include "engine/core/large_array.h"

namespace engine {
namespace {

// Is the point `p` strictly below some other face (a vertical ray up from p hits it)?
bool covered_from_above(const LargeArray<std::array<Vec3, 3>>& corners, const LargeArray<TriangleBox>& boxes,
                        const TriangleBins& bins, Vec3 p, std::size_t self, double tolerance_mm) {
  for (const std::uint32_t index : bins.candidates(p.x, p.y)) {
    const TriangleBox& t = boxes[index];
    if (t.z_max <= p.z + tolerance_mm) break;  // sorted by falling top height
    if (index == self || p.x < t.x_min || p.x > t.x_max || p.y < t.y_min || p.y > t.y_max) continue;
    const Vec3 a = corners[index][0], b = corners[index][1], c = corners[index][2];
    const auto w = xy_barycentric(a, b, c, p.x, p.y, 1e-300);
    if (!w) continue;
    const double l1 = w->l1, l2 = w->l2;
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
  // The topology (components, boundary loops, non-manifold vertices) is a task of its own beside the ray
  // tests below; both only read the mesh.
  tbb::task_group topology;
  topology.run([&] {
    int components = 0;
    face_components(mesh, components);
    analysis.components = components;
    analysis.boundary_loops = static_cast<std::int64_t>(boundary_loops(mesh).size());
    for (const auto vertex : mesh.vertices()) {
      if (mesh.is_isolated(vertex) || mesh.is_manifold(vertex)) continue;
      if (analysis.non_manifold_vertices++ == 0) analysis.first_non_manifold_vertex_mm = to_vec3(mesh.point(vertex));
    }
  });

  // Corners and boxes (120 bytes a face) for the vertical ray tests, indexed by face.
  const std::size_t n = mesh.n_faces();
  LargeArray<std::array<Vec3, 3>> corners(n);
  LargeArray<TriangleBox> boxes(n, TriangleBox{0, 0, 0, 0, 0, 0});
  std::vector<char> live(n, 0);
  constexpr double inf = std::numeric_limits<double>::infinity();
  Vec3 lo{inf, inf, inf}, hi{-inf, -inf, -inf};
  for (const auto face : mesh.faces()) {
    const auto i = static_cast<std::size_t>(face.idx());
    int k = 0;
    for (const auto vertex : mesh.fv_range(face)) corners[i][k++] = to_vec3(mesh.point(vertex));
    boxes[i] = box_of(corners[i][0], corners[i][1], corners[i][2]);
    live[i] = 1;
    lo = {std::min(lo.x, boxes[i].x_min), std::min(lo.y, boxes[i].y_min), std::min(lo.z, boxes[i].z_min)};
    hi = {std::max(hi.x, boxes[i].x_max), std::max(hi.y, boxes[i].y_max), std::max(hi.z, boxes[i].z_max)};
  }
  // Deleted faces (if any) keep a zero box and coincident corners (det 0), so no ray meets them.
  const TriangleBins bins = TriangleBins::of_boxes(boxes, 0);
  const double tolerance_mm = 1e-9 * (1 + (lo.x > hi.x ? 0 : distance(lo, hi)));
  // The ray tests are independent per face, run in parallel; counts are taken afterwards in face order.
  std::vector<char> hidden(n, 0);  // 1 facing down, 2 under another face
  common::parallel_for(n, [&](std::size_t i, unsigned) {
    if (!live[i]) return;
    const Vec3 centroid = (corners[i][0] + corners[i][1] + corners[i][2]) * (1.0 / 3);
    if (mesh.normal(TriMesh::FaceHandle(static_cast<int>(i)))[2] < -1e-9)
      hidden[i] = 1;
    else if (covered_from_above(corners, boxes, bins, centroid, i, tolerance_mm))
      hidden[i] = 2;
  });
  topology.wait();
  for (std::size_t i = 0; i < n; ++i) {
    if (hidden[i] == 0) continue;
    if (hidden[i] == 1) ++analysis.faces_facing_down;
    if (hidden[i] == 2) ++analysis.faces_under_other_faces;
    if (analysis.faces_facing_down + analysis.faces_under_other_faces == 1)
      analysis.first_hidden_face_mm = (corners[i][0] + corners[i][1] + corners[i][2]) * (1.0 / 3);
  }
  return analysis;
}

}  // namespace engine
