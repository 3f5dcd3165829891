#include "engine/mesh/soup_orientation.h"

#include <algorithm>
#include <unordered_map>
#include <utility>
#include <vector>

namespace engine {
namespace {

struct EdgeUse {
  std::int64_t triangle;
  bool forward;  // the triangle runs the edge from its lower to its higher vertex index
};

using EdgeKey = std::pair<std::int64_t, std::int64_t>;

struct EdgeHash {
  std::size_t operator()(const EdgeKey& e) const {
    return static_cast<std::size_t>(static_cast<std::uint64_t>(e.first) * 0x9E3779B97F4A7C15ull ^
                                    static_cast<std::uint64_t>(e.second));
  }
};

using EdgeMap = std::unordered_map<EdgeKey, std::vector<EdgeUse>, EdgeHash>;

EdgeMap build_edge_map(const TriangleSoup& soup) {
  EdgeMap edges;
  edges.reserve(soup.triangles.size() * 2);
  for (std::size_t t = 0; t < soup.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const std::int64_t a = soup.triangles[t][k], b = soup.triangles[t][(k + 1) % 3];
      edges[{std::min(a, b), std::max(a, b)}].push_back({static_cast<std::int64_t>(t), a < b});
    }
  return edges;
}

void flip(std::array<std::int64_t, 3>& triangle) { std::swap(triangle[1], triangle[2]); }

}  // namespace

OrientationResult orient_soup(TriangleSoup& soup) {
  OrientationResult result;
  const EdgeMap edges = build_edge_map(soup);
  for (const auto& [key, uses] : edges)
    if (uses.size() > 2 && result.non_manifold_edges++ == 0)
      result.first_non_manifold_mm = soup.points_mm[static_cast<std::size_t>(key.first)];

  // Adjacency over manifold edges: neighbour and whether both faces run the shared edge the same way
  // (then one of them must be flipped relative to the other).
  const std::size_t n = soup.triangles.size();
  std::vector<std::vector<std::pair<std::int64_t, bool>>> neighbours(n);
  for (const auto& [key, uses] : edges) {
    if (uses.size() != 2) continue;
    const bool same = uses[0].forward == uses[1].forward;
    neighbours[static_cast<std::size_t>(uses[0].triangle)].push_back({uses[1].triangle, same});
    neighbours[static_cast<std::size_t>(uses[1].triangle)].push_back({uses[0].triangle, same});
  }

  std::vector<int> state(n, -1);  // -1 unvisited, 0 keep, 1 flip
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
      if (neighbours[t].size() < 3) closed = false;
      for (const auto& [other, same] : neighbours[t]) {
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
