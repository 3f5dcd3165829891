#include "engine/mesh/soup_cleaning.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <unordered_set>
#include <vector>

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

// Maps each point to its representative (the first point within tolerance in input order).
std::vector<std::int64_t> weld_map(const std::vector<Vec3>& points, double tolerance_mm) {
  std::vector<std::int64_t> representative(points.size());
  if (!(tolerance_mm > 0)) {
    for (std::size_t i = 0; i < points.size(); ++i) representative[i] = static_cast<std::int64_t>(i);
    return representative;
  }
  // Each occupied cell keeps its first representative; further ones are chained through next_in_cell
  // (no vector per cell: one allocation per point was most of the time on large meshes).
  std::unordered_map<CellKey, std::int64_t, CellHash> cells;
  cells.reserve(points.size());
  std::vector<std::int64_t> next_in_cell(points.size(), -1);
  const double tol2 = tolerance_mm * tolerance_mm;
  // Cells counted from the lower corner of the points, so the cell numbers stay small (the tolerance is a
  // fraction of the box) whatever the coordinates' offset from the origin.
  Vec3 lo = points.empty() ? Vec3{} : points.front();
  for (const Vec3& p : points) lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
  auto cell_of = [&](double v, double origin) {
    return static_cast<std::int64_t>(std::min(std::floor((v - origin) / tolerance_mm), 4.0e18));
  };
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec3 p = points[i];
    const CellKey key{cell_of(p.x, lo.x), cell_of(p.y, lo.y), cell_of(p.z, lo.z)};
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
    representative[i] = static_cast<std::int64_t>(i);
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
  const std::vector<std::int64_t> representative = weld_map(soup.points_mm, tolerance_mm);

  struct TriKeyHash {
    std::size_t operator()(const std::array<std::int64_t, 3>& t) const {
      return CellHash{}(CellKey{t[0], t[1], t[2]});
    }
  };
  std::unordered_set<std::array<std::int64_t, 3>, TriKeyHash> seen;
  seen.reserve(soup.triangles.size());
  std::vector<std::array<std::int64_t, 3>> kept;
  kept.reserve(soup.triangles.size());
  for (auto triangle : soup.triangles) {
    for (auto& corner : triangle) corner = representative[static_cast<std::size_t>(corner)];
    const Vec3 a = soup.points_mm[static_cast<std::size_t>(triangle[0])];
    const Vec3 b = soup.points_mm[static_cast<std::size_t>(triangle[1])];
    const Vec3 c = soup.points_mm[static_cast<std::size_t>(triangle[2])];
    if (triangle[0] == triangle[1] || triangle[1] == triangle[2] || triangle[0] == triangle[2] ||
        is_sliver(a, b, c, tolerance_mm)) {
      if (result.degenerate_dropped++ == 0) result.first_degenerate_mm = a;
      continue;
    }
    auto sorted = triangle;
    std::sort(sorted.begin(), sorted.end());
    if (!seen.insert(sorted).second) {
      if (result.duplicates_dropped++ == 0) result.first_duplicate_mm = a;
      continue;
    }
    kept.push_back(triangle);
  }

  // Renumber the points the kept triangles use; count the used points that were welded away.
  std::vector<std::int64_t> new_index(soup.points_mm.size(), -1);
  std::vector<Vec3> points;
  for (auto& triangle : kept)
    for (auto& corner : triangle) {
      auto& slot = new_index[static_cast<std::size_t>(corner)];
      if (slot < 0) {
        slot = static_cast<std::int64_t>(points.size());
        points.push_back(soup.points_mm[static_cast<std::size_t>(corner)]);
      }
      corner = slot;
    }
  for (std::size_t i = 0; i < representative.size(); ++i)
    if (new_index[static_cast<std::size_t>(representative[i])] >= 0 && representative[i] != static_cast<std::int64_t>(i))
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
