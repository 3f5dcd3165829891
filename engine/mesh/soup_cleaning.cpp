#include "engine/mesh/soup_cleaning.h"

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cmath>
#include <unordered_map>
#include <vector>

#include <tbb/parallel_sort.h>

#include "common/parallel_for.h"

namespace engine {
namespace {

struct CellKey {
  std::int64_t x, y, z;
  bool operator==(const CellKey&) const = default;
};

struct CellHash {
  std::size_t operator()(const CellKey& k) const {
    std::uint64_t h = static_cast<std::uint64_t>(k.x) * 0x9E3779B97F4A7C15ull;
    h ^= static_cast<std::uint64_t>(k.y) * 0xC2B2AE3D27D4EB4Full + (h << 6) + (h >> 2);
    h ^= static_cast<std::uint64_t>(k.z) * 0x165667B19E3779F9ull + (h << 6) + (h >> 2);
    return static_cast<std::size_t>(h);
  }
};

// Marks the points that have another point within tolerance ("crowded"). Cells tolerance_mm wide are sorted
// lexicographically; for each of the 9 (dx, dy) column offsets one pointer sweeps the sorted cells, since the
// neighbour range (x+dx, y+dy, z-1 .. z+1) of a cell only moves forward as the cell does. Sequential memory
// access, no hash lookups: on a clean mesh almost no point is crowded.
std::vector<char> crowded_points(const LargeArray<Vec3>& points, const LargeArray<CellKey>& keys, double tol2) {
  LargeArray<std::uint32_t> order(points.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<std::uint32_t>(i);
  auto less = [](const CellKey& a, const CellKey& b) {
    return a.x != b.x ? a.x < b.x : a.y != b.y ? a.y < b.y : a.z < b.z;
  };
  // A total order (ties by index): the same order whatever the sort's split.
  tbb::parallel_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    return less(keys[a], keys[b]) || (keys[a] == keys[b] && a < b);
  });
  LargeArray<std::size_t> cell_start;  // runs of equal keys in `order`
  for (std::size_t k = 0; k < order.size(); ++k)
    if (k == 0 || !(keys[order[k]] == keys[order[k - 1]])) cell_start.push_back(k);
  const std::size_t cells = cell_start.size();
  cell_start.push_back(order.size());
  auto key_of = [&](std::size_t c) { return keys[order[cell_start[c]]]; };
  // One sweep per column offset, each on its own core with its own marks; a point is crowded if any marks it.
  std::vector<std::vector<char>> marks(9);
  common::parallel_for(
      9,
      [&](std::size_t column, unsigned) {
        const int dx = static_cast<int>(column / 3) - 1, dy = static_cast<int>(column % 3) - 1;
        std::vector<char>& crowded = marks[column];
        crowded.assign(points.size(), 0);
        std::size_t k = 0;
        for (std::size_t c = 0; c < cells; ++c) {
          const CellKey u = key_of(c);
          const CellKey first{u.x + dx, u.y + dy, u.z - 1}, last{u.x + dx, u.y + dy, u.z + 1};
          while (k < cells && less(key_of(k), first)) ++k;
          for (std::size_t n = k; n < cells && !less(last, key_of(n)); ++n)
            for (std::size_t a = cell_start[c]; a < cell_start[c + 1]; ++a)
              for (std::size_t b = cell_start[n]; b < cell_start[n + 1]; ++b) {
                if (order[a] == order[b]) continue;
                const Vec3 d = points[order[a]] - points[order[b]];
                if (d.dot(d) <= tol2) crowded[order[a]] = crowded[order[b]] = 1;
              }
        }
      },
      1);
  std::vector<char> crowded(points.size(), 0);
  common::parallel_for(
      crowded.size(),
      [&](std::size_t i, unsigned) {
        for (const std::vector<char>& column : marks) crowded[i] |= column[i];
      },
      4096);
  return crowded;
}

// Maps each point to its representative (the first point within tolerance in input order).
LargeArray<std::int64_t> weld_map(const LargeArray<Vec3>& points, double tolerance_mm) {
  LargeArray<std::int64_t> representative(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) representative[i] = static_cast<std::int64_t>(i);
  if (!(tolerance_mm > 0) || points.empty()) return representative;
  const double tol2 = tolerance_mm * tolerance_mm;
  // Cells counted from the lower corner of the points, so the cell numbers stay small (the tolerance is a
  // fraction of the box) whatever the coordinates' offset from the origin.
  Vec3 lo = points.front();
  for (const Vec3& p : points) lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
  auto cell_of = [&](double v, double origin) {
    return static_cast<std::int64_t>(std::min(std::floor((v - origin) / tolerance_mm), 4.0e18));
  };
  LargeArray<CellKey> keys(points.size());
  common::parallel_for(points.size(), [&](std::size_t i, unsigned) {
    keys[i] = {cell_of(points[i].x, lo.x), cell_of(points[i].y, lo.y), cell_of(points[i].z, lo.z)};
  });
  // A point with no other point within tolerance is its own representative and nobody else's, so the
  // sequential weld below only needs the crowded points (same result, a small fraction of the work).
  const std::vector<char> crowded = crowded_points(points, keys, tol2);

  // Each occupied cell keeps its first representative; further ones are chained through next_in_cell.
  std::unordered_map<CellKey, std::int64_t, CellHash> cells;
  LargeArray<std::int64_t> next_in_cell(points.size(), -1);
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!crowded[i]) continue;
    const Vec3 p = points[i];
    const CellKey key = keys[i];
    std::int64_t found = -1;
    for (int dx = -1; dx <= 1 && found < 0; ++dx)
      for (int dy = -1; dy <= 1 && found < 0; ++dy)
        for (int dz = -1; dz <= 1 && found < 0; ++dz) {
          const auto cell = cells.find({key.x + dx, key.y + dy, key.z + dz});
          if (cell == cells.end()) continue;
          for (std::int64_t j = cell->second; j >= 0; j = next_in_cell[static_cast<std::size_t>(j)]) {
            const Vec3 d = points[static_cast<std::size_t>(j)] - p;
            if (d.dot(d) <= tol2) {
              found = j;
              break;
            }
          }
        }
    if (found >= 0) {
      representative[i] = found;
      continue;
    }
    const auto [cell, inserted] = cells.try_emplace(key, static_cast<std::int64_t>(i));
    if (!inserted) {
      next_in_cell[i] = cell->second;
      cell->second = static_cast<std::int64_t>(i);
    }
  }
  return representative;
}

bool is_sliver(Vec3 a, Vec3 b, Vec3 c, double tolerance_mm) {
  const double twice_area = (b - a).cross(c - a).norm();
  const double longest = std::max({distance(a, b), distance(b, c), distance(c, a)});
  if (longest == 0) return true;
  return twice_area / longest <= std::max(tolerance_mm, 1e-15 * longest);
}

}  // namespace

CleaningResult clean_soup(TriangleSoup& soup, double tolerance_mm) {
  CleaningResult result;
  const LargeArray<std::int64_t> representative = weld_map(soup.points_mm, tolerance_mm);

  // Pass 1: weld the corners, mark degenerate triangles.
  const std::size_t n = soup.triangles.size();
  LargeBuffer<std::array<std::int64_t, 3>> welded(n);
  std::vector<char> status(n, 0);  // 0 kept, 1 degenerate, 2 duplicate
  common::parallel_for(n, [&](std::size_t t, unsigned) {
    auto& triangle = welded[t];
    triangle = soup.triangles[t];
    for (auto& corner : triangle) corner = representative[static_cast<std::size_t>(corner)];
    const Vec3 a = soup.points_mm[static_cast<std::size_t>(triangle[0])];
    const Vec3 b = soup.points_mm[static_cast<std::size_t>(triangle[1])];
    const Vec3 c = soup.points_mm[static_cast<std::size_t>(triangle[2])];
    if (triangle[0] == triangle[1] || triangle[1] == triangle[2] || triangle[0] == triangle[2] ||
        is_sliver(a, b, c, tolerance_mm))
      status[t] = 1;
  });
  // Pass 2: a repeat of an earlier non-degenerate triangle's corners is a duplicate. Repeats share their
  // lowest corner, so the triangles are bucketed by it (counting sort) and each bucket sorted by the other two
  // corners, then by input order: in a run of equal corners all but the first are duplicates.
  LargeBuffer<std::array<std::int64_t, 3>> sorted(n);  // of the kept triangles only
  LargeArray<std::uint64_t> bucket_start(soup.points_mm.size() + 1, 0);
  common::parallel_for(n, [&](std::size_t t, unsigned) {
    if (status[t] != 0) return;
    sorted[t] = welded[t];
    std::sort(sorted[t].begin(), sorted[t].end());
  });
  for (std::size_t t = 0; t < n; ++t)
    if (status[t] == 0) ++bucket_start[static_cast<std::size_t>(sorted[t][0]) + 1];
  for (std::size_t v = 1; v < bucket_start.size(); ++v) bucket_start[v] += bucket_start[v - 1];
  LargeArray<std::uint32_t> by_corner(bucket_start.back());
  {
    LargeArray<std::uint64_t> fill(bucket_start.begin(), bucket_start.end() - 1);
    for (std::size_t t = 0; t < n; ++t)
      if (status[t] == 0) by_corner[fill[static_cast<std::size_t>(sorted[t][0])]++] = static_cast<std::uint32_t>(t);
  }
  // Buckets are disjoint: each is sorted and marked on its own.
  common::parallel_for(bucket_start.size() - 1, [&](std::size_t v, unsigned) {
    const auto first = by_corner.begin() + static_cast<std::ptrdiff_t>(bucket_start[v]);
    const auto last = by_corner.begin() + static_cast<std::ptrdiff_t>(bucket_start[v + 1]);
    if (last - first < 2) return;
    std::sort(first, last, [&](std::uint32_t x, std::uint32_t y) {
      return sorted[x][1] != sorted[y][1]   ? sorted[x][1] < sorted[y][1]
             : sorted[x][2] != sorted[y][2] ? sorted[x][2] < sorted[y][2]
                                            : x < y;
    });
    for (auto it = first + 1; it != last; ++it)
      if (sorted[*it][1] == sorted[*(it - 1)][1] && sorted[*it][2] == sorted[*(it - 1)][2]) status[*it] = 2;
  });
  // The first degenerate and duplicate triangles, for the report; the kept ones in order, on every core.
  for (std::size_t t = 0; t < n; ++t) {
    if (status[t] == 0) continue;
    const Vec3 a = soup.points_mm[static_cast<std::size_t>(welded[t][0])];
    if (status[t] == 1 && result.degenerate_dropped++ == 0) result.first_degenerate_mm = a;
    if (status[t] == 2 && result.duplicates_dropped++ == 0) result.first_duplicate_mm = a;
  }
  LargeArray<std::array<std::int64_t, 3>> kept;
  common::parallel_compact(
      n, [&](std::size_t t) { return status[t] == 0; }, [&](std::size_t count) { kept.assign(count, {}); },
      [&](std::size_t t, std::size_t slot) { kept[slot] = welded[t]; });

  // Renumber the points the kept triangles use, in order of their first corner (found on every core as the
  // least corner naming each point); count the used points that were welded away.
  const std::size_t corners = 3 * kept.size();
  const auto point_at = [&](std::size_t c) { return static_cast<std::size_t>(kept[c / 3][c % 3]); };
  LargeArray<std::uint64_t> first_corner(soup.points_mm.size(), UINT64_MAX);
  common::parallel_for(corners, [&](std::size_t c, unsigned) {
    std::atomic_ref<std::uint64_t> first(first_corner[point_at(c)]);
    std::uint64_t seen = first.load(std::memory_order_relaxed);
    while (c < seen && !first.compare_exchange_weak(seen, c, std::memory_order_relaxed)) {
    }
  });
  LargeArray<std::int64_t> new_index(soup.points_mm.size(), -1);
  LargeArray<Vec3> points;
  common::parallel_compact(
      corners, [&](std::size_t c) { return first_corner[point_at(c)] == c; },
      [&](std::size_t count) { points.assign(count, Vec3{}); },
      [&](std::size_t c, std::size_t slot) {
        new_index[point_at(c)] = static_cast<std::int64_t>(slot);
        points[slot] = soup.points_mm[point_at(c)];
      });
  common::parallel_for(kept.size(), [&](std::size_t t, unsigned) {
    for (auto& corner : kept[t]) corner = new_index[static_cast<std::size_t>(corner)];
  });
  for (std::size_t i = 0; i < representative.size(); ++i)
    if (new_index[static_cast<std::size_t>(representative[i])] >= 0 &&
        representative[i] != static_cast<std::int64_t>(i))
      ++result.welded_vertices;
  soup.points_mm = std::move(points);
  soup.triangles = std::move(kept);
  return result;
}

void soup_bounds(const TriangleSoup& soup, Vec3& min_mm, Vec3& max_mm) {
  if (soup.points_mm.empty()) {
    min_mm = max_mm = Vec3{};
    return;
  }
  min_mm = max_mm = soup.points_mm.front();
  for (const Vec3& p : soup.points_mm) {
    min_mm = {std::min(min_mm.x, p.x), std::min(min_mm.y, p.y), std::min(min_mm.z, p.z)};
    max_mm = {std::max(max_mm.x, p.x), std::max(max_mm.y, p.y), std::max(max_mm.z, p.z)};
  }
}

}  // namespace engine
