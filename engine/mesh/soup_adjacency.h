#pragma once
// What a soup's triangles share, without a mesh: every triangle's use of an edge, grouped by edge, and a scan
// of the corners by vertex. The orientation and the half-edge builder both start from these.
#include <cstddef>
#include <cstdint>

#include "common/parallel_for.h"
#include "engine/core/large_array.h"
#include "engine/mesh/triangle_soup.h"

namespace engine {

/// One triangle's use of an edge: the edge from its corner `side` to corner `side + 1` (mod 3).
struct EdgeUse {
  std::int64_t low, high;  // the edge's vertex indices, low < high
  std::int64_t triangle;
  bool forward;       // the triangle runs the edge from low to high
  std::uint8_t side;  // which of the triangle's three edges it is
};

/// Every edge use of `soup` (triangles without repeated corners), sorted by (low, high, triangle): the uses
/// of an edge lie together, the first triangle first. O(uses), on every core.
LargeBuffer<EdgeUse> sorted_edge_uses(const TriangleSoup& soup);

/// The index past the last use of the edge of uses[i] (sorted as sorted_edge_uses returns them).
inline std::size_t edge_uses_end(const LargeBuffer<EdgeUse>& uses, std::size_t i) {
  std::size_t j = i + 1;
  while (j < uses.size() && uses[j].low == uses[i].low && uses[j].high == uses[i].high) ++j;
  return j;
}

/// Calls take(triangle, corner, vertex) for every corner of `soup`, on every core, with the vertices split
/// into one range a worker: each worker reads every triangle and takes the corners in its range, so the calls
/// for one vertex come in triangle order on one thread (a per-vertex result needs no atomics and does not
/// depend on the split).
template <class Take>
void for_corners_by_vertex(const TriangleSoup& soup, Take&& take) {
  const std::size_t vertices = soup.points_mm.size(), ranges = common::worker_slots();
  common::parallel_for(
      ranges,
      [&](std::size_t r, unsigned) {
        const auto lo = static_cast<std::int64_t>(vertices * r / ranges);
        const auto hi = static_cast<std::int64_t>(vertices * (r + 1) / ranges);
        for (std::size_t t = 0; t < soup.triangles.size(); ++t)
          for (int k = 0; k < 3; ++k)
            if (soup.triangles[t][k] >= lo && soup.triangles[t][k] < hi) take(t, k, soup.triangles[t][k]);
      },
      1);
}

}  // namespace engine
