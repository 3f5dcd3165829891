#include "engine/mesh/mesh_analysis.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <array>
#include <atomic>
#include <vector>

#include <tbb/task_group.h>

#include "common/parallel_for.h"
#include "engine/geometry/triangle_bins.h"
#include "engine/geometry/xy_barycentric.h"
#include "engine/core/face_vertices.h"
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

// A face whose cross product leans down by more than this (relative to its length) faces down however its
// normal is rounded: the ray test passes over it.
constexpr double kClearlyDownRelative = 1e-6;

// A union-find over faces whose links are made on every core: a root is only ever pointed at a smaller root, by
// compare-and-swap, so every component ends with its smallest face as its root, whatever the order of the links.
class ConcurrentFaceSets {
 public:
  explicit ConcurrentFaceSets(std::size_t n) : parent_(n) {
    common::parallel_for(n, [&](std::size_t i, unsigned) { parent_[i] = static_cast<std::uint32_t>(i); });
  }
  std::uint32_t root(std::uint32_t x) {
    for (;;) {
      const std::uint32_t p = load(x);
      if (p == x) return x;
      const std::uint32_t g = load(p);
      // Path halving: x is pointed past p at g (an ancestor of it too), if no other worker moved it meanwhile.
      std::uint32_t expected = p;
      if (g != p) std::atomic_ref(parent_[x]).compare_exchange_weak(expected, g, std::memory_order_relaxed);
      x = g;
    }
  }
  void unite(std::uint32_t a, std::uint32_t b) {
    for (;;) {
      a = root(a), b = root(b);
      if (a == b) return;
      if (a < b) std::swap(a, b);
      std::uint32_t expected = a;  // a is still a root: point it at b
      if (std::atomic_ref(parent_[a]).compare_exchange_strong(expected, b, std::memory_order_relaxed)) return;
    }
  }

 private:
  std::uint32_t load(std::uint32_t x) { return std::atomic_ref(parent_[x]).load(std::memory_order_relaxed); }
  LargeArray<std::uint32_t> parent_;
};

}  // namespace

std::vector<int> face_components(const TriMesh& mesh, int& count) {
  const std::size_t n = mesh.n_faces();
  ConcurrentFaceSets sets(n);
  common::parallel_for(mesh.n_edges(), [&](std::size_t e, unsigned) {
    const TriMesh::EdgeHandle edge(static_cast<int>(e));
    if (mesh.has_edge_status() && mesh.status(edge).deleted()) return;
    const auto f0 = mesh.face_handle(mesh.halfedge_handle(edge, 0)),
               f1 = mesh.face_handle(mesh.halfedge_handle(edge, 1));
    if (f0.is_valid() && f1.is_valid())
      sets.unite(static_cast<std::uint32_t>(f0.idx()), static_cast<std::uint32_t>(f1.idx()));
  });
  // Numbered in the order of their first faces, as a search seeded from each face in turn would number them.
  LargeArray<std::uint32_t> root(n);
  common::parallel_for(n, [&](std::size_t i, unsigned) { root[i] = sets.root(static_cast<std::uint32_t>(i)); });
  std::vector<int> component(n, -1);
  count = 0;
  for (const auto face : mesh.faces()) {  // skips deleted faces
    const auto i = static_cast<std::uint32_t>(face.idx());
    component[i] = root[i] == i ? count++ : component[root[i]];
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

FaceCornerTable face_corners(const TriMesh& mesh) {
  FaceCornerTable corners;
  corners.corners_mm.resize(mesh.n_faces());
  corners.live.assign(mesh.n_faces(), 0);
  const LargeBuffer<FaceVertices> faces = face_vertices(mesh);
  common::parallel_for(faces.size(), [&](std::size_t i, unsigned) {
    if (!faces[i].live) return;  // a deleted face keeps coincident corners and live 0
    for (int k = 0; k < 3; ++k)
      corners.corners_mm[i][k] = to_vec3(mesh.point(TriMesh::VertexHandle(faces[i].corner[k])));
    corners.live[i] = 1;
  });
  return corners;
}

FaceCornerTable face_corners(const TriangleSoup& soup) {
  FaceCornerTable corners;
  corners.corners_mm.resize(soup.triangles.size());
  corners.live.assign(soup.triangles.size(), 1);
  common::parallel_for(soup.triangles.size(), [&](std::size_t i, unsigned) {
    for (int k = 0; k < 3; ++k)
      corners.corners_mm[i][k] = soup.points_mm[static_cast<std::size_t>(soup.triangles[i][k])];
  });
  return corners;
}

std::vector<char> faces_covered_from_above(const FaceCornerTable& faces) {
  const auto& corners = faces.corners_mm;
  const std::size_t n = corners.size();
  // Boxes (48 bytes a face) for the bins; a face not live keeps a zero box, so no ray meets it.
  LargeArray<TriangleBox> boxes(n, TriangleBox{0, 0, 0, 0, 0, 0});
  common::parallel_for(n, [&](std::size_t i, unsigned) {
    if (faces.live[i]) boxes[i] = box_of(corners[i][0], corners[i][1], corners[i][2]);
  });
  constexpr double inf = std::numeric_limits<double>::infinity();
  Vec3 lo{inf, inf, inf}, hi{-inf, -inf, -inf};
  for (std::size_t i = 0; i < n; ++i) {
    if (!faces.live[i]) continue;
    lo = {std::min(lo.x, boxes[i].x_min), std::min(lo.y, boxes[i].y_min), std::min(lo.z, boxes[i].z_min)};
    hi = {std::max(hi.x, boxes[i].x_max), std::max(hi.y, boxes[i].y_max), std::max(hi.z, boxes[i].z_max)};
  }
  const TriangleBins bins = TriangleBins::of_boxes(boxes, 0);
  const double tolerance_mm = 1e-9 * (1 + (lo.x > hi.x ? 0 : distance(lo, hi)));
  std::vector<char> covered(n, 0);
  common::parallel_for(n, [&](std::size_t i, unsigned) {
    if (!faces.live[i]) return;
    const Vec3 a = corners[i][0], b = corners[i][1], c = corners[i][2];
    const Vec3 normal = (b - a).cross(c - a);
    if (normal.z < -kClearlyDownRelative * normal.norm()) return;  // facing down by any rounding of its normal
    covered[i] = covered_from_above(corners, boxes, bins, (a + b + c) * (1.0 / 3), i, tolerance_mm);
  });
  return covered;
}

MeshAnalysis analyse_mesh(const TriMesh& mesh, const std::vector<char>* covered) {
  MeshAnalysis analysis;
  // The topology's three parts are tasks of their own beside the ray tests below; all only read the mesh.
  tbb::task_group topology;
  topology.run([&] {
    int components = 0;
    face_components(mesh, components);
    analysis.components = components;
  });
  topology.run([&] { analysis.boundary_loops = static_cast<std::int64_t>(boundary_loops(mesh).size()); });
  std::vector<char> non_manifold(mesh.n_vertices(), 0);
  common::parallel_for(mesh.n_vertices(), [&](std::size_t i, unsigned) {
    const TriMesh::VertexHandle vertex(static_cast<int>(i));
    non_manifold[i] = !mesh.is_isolated(vertex) && !mesh.is_manifold(vertex);
  });
  for (std::size_t i = 0; i < non_manifold.size(); ++i) {
    if (!non_manifold[i]) continue;
    if (analysis.non_manifold_vertices++ == 0)
      analysis.first_non_manifold_vertex_mm = to_vec3(mesh.point(TriMesh::VertexHandle(static_cast<int>(i))));
  }
  std::vector<char> own_covered;
  if (covered == nullptr) {
    own_covered = faces_covered_from_above(face_corners(mesh));
    covered = &own_covered;
  }
  topology.wait();
  // Counts in face order, so the first hidden face does not depend on the split.
  for (const auto face : mesh.faces()) {
    const auto i = static_cast<std::size_t>(face.idx());
    const bool facing_down = mesh.normal(face)[2] < -1e-9;
    if (!facing_down && !(*covered)[i]) continue;
    if (facing_down)
      ++analysis.faces_facing_down;
    else
      ++analysis.faces_under_other_faces;
    if (analysis.faces_facing_down + analysis.faces_under_other_faces == 1) {
      Vec3 centroid{0, 0, 0};
      for (const auto vertex : mesh.fv_range(face)) centroid = centroid + to_vec3(mesh.point(vertex));
      analysis.first_hidden_face_mm = centroid * (1.0 / 3);
    }
  }
  return analysis;
}

}  // namespace engine
