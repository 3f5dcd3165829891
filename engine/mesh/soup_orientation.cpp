#include "engine/mesh/soup_orientation.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include "engine/mesh/soup_adjacency.h"

namespace engine {
namespace {

// Up to three neighbours across manifold edges, and whether both run the shared edge the same way.
struct Neighbours {
  std::array<std::int64_t, 3> other{-1, -1, -1};
  std::array<bool, 3> same{};
  int count = 0;
};

void flip(std::array<std::int64_t, 3>& triangle) { std::swap(triangle[1], triangle[2]); }

}  // namespace

OrientationResult orient_soup(TriangleSoup& soup) {
  OrientationResult result;
  const LargeBuffer<EdgeUse> uses = sorted_edge_uses(soup);
  const std::size_t n = soup.triangles.size();
  // Each triangle's neighbours across its manifold edges (two uses), in the order of its uses in `uses` (the
  // order a walk of the sorted uses appends them, which the walk below follows), on every core.
  LargeBuffer<std::uint64_t> use_of(3 * n);  // the index in `uses` of each (triangle, side)
  common::parallel_for(uses.size(), [&](std::size_t i, unsigned) {
    use_of[3 * static_cast<std::size_t>(uses[i].triangle) + uses[i].side] = i;
  });
  const auto same_edge = [&](std::size_t i, std::size_t j) {
    return uses[i].low == uses[j].low && uses[i].high == uses[j].high;
  };
  LargeBuffer<Neighbours> neighbours(n);
  common::parallel_for(n, [&](std::size_t t, unsigned) {
    std::array<std::uint64_t, 3> mine{use_of[3 * t], use_of[3 * t + 1], use_of[3 * t + 2]};
    std::sort(mine.begin(), mine.end());
    Neighbours entry;
    for (const std::uint64_t i : mine) {
      std::size_t first = i;
      while (first > 0 && same_edge(first - 1, i)) --first;
      if (edge_uses_end(uses, first) - first != 2) continue;
      const EdgeUse& other = uses[first == i ? i + 1 : first];
      entry.other[entry.count] = other.triangle;
      entry.same[entry.count] = uses[i].forward == other.forward;
      ++entry.count;
    }
    neighbours[t] = entry;
  });
  // Edges with more than two uses: counted, and the first of them (in `uses`) reported.
  struct alignas(64) Crowded {
    std::int64_t edges = 0;
    std::size_t first = SIZE_MAX;
  };
  std::vector<Crowded> crowded(common::worker_slots());
  common::parallel_for(uses.size(), [&](std::size_t i, unsigned worker) {
    if ((i > 0 && same_edge(i - 1, i)) || edge_uses_end(uses, i) - i <= 2) return;
    ++crowded[worker].edges;
    crowded[worker].first = std::min(crowded[worker].first, i);
  });
  std::size_t first_crowded = SIZE_MAX;
  for (const Crowded& c : crowded)
    result.non_manifold_edges += c.edges, first_crowded = std::min(first_crowded, c.first);
  if (first_crowded != SIZE_MAX)
    result.first_non_manifold_mm = soup.points_mm[static_cast<std::size_t>(uses[first_crowded].low)];

  LargeArray<int> state(n, -1);  // -1 unvisited, 0 keep, 1 flip
  std::vector<std::int64_t> patch, queue;
  for (std::size_t seed = 0; seed < n; ++seed) {
    if (state[seed] >= 0) continue;
    patch.clear();
    queue.assign(1, static_cast<std::int64_t>(seed));
    state[seed] = 0;
    bool closed = true;
    for (std::size_t head = 0; head < queue.size(); ++head) {
      const auto t = static_cast<std::size_t>(queue[head]);
      patch.push_back(queue[head]);
      if (neighbours[t].count < 3) closed = false;
      for (int k = 0; k < neighbours[t].count; ++k) {
        const std::int64_t other = neighbours[t].other[k];
        const bool same = neighbours[t].same[k];
        const int wanted = state[t] ^ (same ? 1 : 0);
        int& s = state[static_cast<std::size_t>(other)];
        if (s < 0) {
          s = wanted;
          queue.push_back(other);
        } else if (s != wanted && t < static_cast<std::size_t>(other)) {
          if (result.non_orientable_edges++ == 0)
            result.first_non_orientable_mm = soup.points_mm[static_cast<std::size_t>(soup.triangles[t][0])];
        }
      }
    }
    for (const std::int64_t t : patch)
      if (state[static_cast<std::size_t>(t)] == 1) flip(soup.triangles[static_cast<std::size_t>(t)]);

    // Up on average (open patch) or outwards (closed patch): decided by projected area or volume.
    double up = 0, volume = 0;
    for (const std::int64_t t : patch) {
      const auto& tri = soup.triangles[static_cast<std::size_t>(t)];
      const Vec3 a = soup.points_mm[static_cast<std::size_t>(tri[0])];
      const Vec3 b = soup.points_mm[static_cast<std::size_t>(tri[1])];
      const Vec3 c = soup.points_mm[static_cast<std::size_t>(tri[2])];
      up += (b - a).cross(c - a).z;
      volume += a.dot(b.cross(c));
    }
    const bool reverse = closed ? volume < 0 : up < 0;
    for (const std::int64_t t : patch) {
      const bool flipped = (state[static_cast<std::size_t>(t)] == 1) != reverse;
      if (reverse) flip(soup.triangles[static_cast<std::size_t>(t)]);
      if (flipped) ++result.faces_flipped;
    }
  }
  return result;
}

}  // namespace engine
