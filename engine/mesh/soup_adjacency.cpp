#include "engine/mesh/soup_adjacency.h"

#include <algorithm>

namespace engine {

LargeBuffer<EdgeUse> sorted_edge_uses(const TriangleSoup& soup) {
  // Counting sort by the low vertex (linear), then each vertex's few uses sorted by (high, triangle): the
  // same order as one std::sort of all uses, without its n log n. The uses of a low vertex are counted and
  // filed by one worker, in triangle order (edge k of a triangle is counted at its corner k when that is the
  // low end, else at corner k + 1), so they arrive almost sorted.
  LargeArray<std::uint64_t> start(soup.points_mm.size() + 1, 0);
  const auto low_uses = [&](std::size_t t, int k, auto&& take) {
    const auto& triangle = soup.triangles[t];
    for (const int side : {k, (k + 2) % 3}) {  // the two edges at corner k
      const std::int64_t a = triangle[side], b = triangle[(side + 1) % 3];
      if (std::min(a, b) == triangle[k]) take(side, a, b);
    }
  };
  for_corners_by_vertex(soup, [&](std::size_t t, int k, std::int64_t v) {
    low_uses(t, k, [&](int, std::int64_t, std::int64_t) { ++start[static_cast<std::size_t>(v) + 1]; });
  });
  for (std::size_t v = 1; v < start.size(); ++v) start[v] += start[v - 1];
  LargeBuffer<EdgeUse> uses(soup.triangles.size() * 3);  // every slot filed below: each side has one low end
  {
    LargeArray<std::uint64_t> fill(start.begin(), start.end() - 1);
    for_corners_by_vertex(soup, [&](std::size_t t, int k, std::int64_t v) {
      low_uses(t, k, [&](int side, std::int64_t a, std::int64_t b) {
        uses[fill[static_cast<std::size_t>(v)]++] = {v, std::max(a, b), static_cast<std::int64_t>(t), a < b,
                                                     static_cast<std::uint8_t>(side)};
      });
    });
  }
  common::parallel_for(start.size() - 1, [&](std::size_t v, unsigned) {  // each vertex's uses on their own
    const auto first = uses.begin() + static_cast<std::ptrdiff_t>(start[v]);
    const auto last = uses.begin() + static_cast<std::ptrdiff_t>(start[v + 1]);
    if (last - first > 1)
      std::sort(first, last, [](const EdgeUse& x, const EdgeUse& y) {
        return x.high != y.high ? x.high < y.high : x.triangle < y.triangle;
      });
  });
  return uses;
}

}  // namespace engine
