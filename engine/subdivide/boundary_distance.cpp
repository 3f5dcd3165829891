#include "engine/subdivide/boundary_distance.h"

#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <queue>
#include <utility>

#include "engine/subdivide/edge_collapse.h"

namespace engine {
namespace {

using VertexHandle = TriMesh::VertexHandle;

double length(const TriangleList& list, std::uint32_t a, std::uint32_t b) {
  return edge_measure(list, a, b, list.interval_mm[a]);
}

// The unfolding update of c from a and b (see the header's picture); the edge path where it does not apply.
double triangle_update(double t_a, double t_b, double ab, double ac, double bc) {
  const double by_edges = std::min(t_a + ac, t_b + bc);
  if (!(ab > 0)) return by_edges;
  // c at (cx, cy > 0), a at the origin, b at (ab, 0).
  const double cx = (ac * ac - bc * bc + ab * ab) / (2 * ab);
  const double cy_sq = ac * ac - cx * cx;
  // The source at (sx, sy < 0).
  const double sx = (t_a * t_a - t_b * t_b + ab * ab) / (2 * ab);
  const double sy_sq = t_a * t_a - sx * sx;
  if (!(cy_sq > 0) || !(sy_sq >= 0)) return by_edges;
  const double cy = std::sqrt(cy_sq), sy = -std::sqrt(sy_sq);
  // Where the segment from S to c crosses y = 0.
  const double x_cross = sx + (cx - sx) * (-sy) / (cy - sy);
  if (x_cross < 0 || x_cross > ab) return by_edges;
  return std::min(by_edges, std::hypot(cx - sx, cy - sy));
}

}  // namespace

std::vector<double> boundary_distance_in_intervals(const TriMesh& mesh, const TriangleList& list) {
  const std::size_t n = list.vertex_count();
  std::vector<double> value(n, std::numeric_limits<double>::infinity());
  std::vector<std::uint8_t> accepted(n, 0);
  using Entry = std::pair<double, std::uint32_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> front;
  for (const auto v : mesh.vertices()) {
    if (!mesh.is_boundary(v)) continue;
    value[v.idx()] = 0;
    front.push({0.0, static_cast<std::uint32_t>(v.idx())});
  }
  auto offer = [&](std::uint32_t c, double t) {
    if (accepted[c] || !(t < value[c])) return;
    value[c] = t;
    front.push({t, c});
  };
  while (!front.empty()) {
    const auto [t, a] = front.top();
    front.pop();
    if (accepted[a] || t > value[a]) continue;
    accepted[a] = 1;
    const VertexHandle va(static_cast<int>(a));
    for (const auto w : mesh.vv_range(va)) {
      const auto c = static_cast<std::uint32_t>(w.idx());
      offer(c, t + length(list, a, c));
    }
    // Every face of a: with a second accepted corner b, update the third corner c.
    for (const auto face : mesh.vf_range(va)) {
      std::uint32_t corner[3];
      int k = 0;
      for (const auto v : mesh.fv_range(face)) {
        if (k < 3) corner[k] = static_cast<std::uint32_t>(v.idx());
        ++k;
      }
      if (k != 3) continue;
      for (int i = 0; i < 3; ++i) {
        const std::uint32_t b = corner[i], c = corner[(i + 1) % 3];
        if (b == a || c == a) continue;
        for (const auto& [known, unknown] : {std::pair{b, c}, std::pair{c, b}}) {
          if (!accepted[known] || accepted[unknown]) continue;
          // Two boundary vertices joined across the area (a corner cut off) are no front between them.
          if (value[a] == 0 && value[known] == 0 &&
              !mesh.is_boundary(mesh.edge_handle(mesh.find_halfedge(va, VertexHandle(static_cast<int>(known))))))
            continue;
          offer(unknown, triangle_update(value[a], value[known], length(list, a, known), length(list, a, unknown),
                                         length(list, known, unknown)));
        }
      }
    }
  }
  return value;
}

}  // namespace engine
