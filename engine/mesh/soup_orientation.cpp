#include "engine/mesh/soup_orientation.h"

#include <algorithm>
#include <array>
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
  const LargeArray<EdgeUse> uses = sorted_edge_uses(soup);
  const std::size_t n = soup.triangles.size();
  LargeArray<Neighbours> neighbours(n);
  for (std::size_t i = 0; i < uses.size();) {
    const std::size_t j = edge_uses_end(uses, i);
    if (j - i > 2 && result.non_manifold_edges++ == 0)
      result.first_non_manifold_mm = soup.points_mm[static_cast<std::size_t>(uses[i].low)];
    if (j - i == 2) {
      const bool same = uses[i].forward == uses[i + 1].forward;
      for (int side = 0; side < 2; ++side) {
        Neighbours& entry = neighbours[static_cast<std::size_t>(uses[i + side].triangle)];
        if (entry.count < 3) {
          entry.other[entry.count] = uses[i + 1 - side].triangle;
          entry.same[entry.count] = same;
          ++entry.count;
        }
      }
    }
    i = j;
  }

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
