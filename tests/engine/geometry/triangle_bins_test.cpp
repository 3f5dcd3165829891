#include "engine/geometry/triangle_bins.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <set>

namespace engine {
namespace {

std::vector<DropTriangle> random_triangles(int count, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> centre(-20, 20), offset(-2, 2), height(-5, 5);
  std::vector<DropTriangle> triangles;
  for (int i = 0; i < count; ++i) {
    const Vec3 c{centre(rng), centre(rng), height(rng)};
    // Every tenth triangle is long: it must be listed in every bin it crosses.
    const double stretch = i % 10 == 0 ? 8 : 1;
    triangles.push_back(make_drop_triangle(c + Vec3{offset(rng) * stretch, offset(rng), offset(rng)},
                                           c + Vec3{offset(rng), offset(rng) * stretch, offset(rng)},
                                           c + Vec3{offset(rng), offset(rng), offset(rng)}, i));
  }
  return triangles;
}

double box_distance2(const DropTriangle& t, double x, double y) {
  const double dx = std::max({t.x_min - x, x - t.x_max, 0.0}), dy = std::max({t.y_min - y, y - t.y_max, 0.0});
  return dx * dx + dy * dy;
}

TEST(TriangleBins, CandidatesHoldEveryTriangleAboveThePointHighestFirst) {
  const std::vector<DropTriangle> triangles = random_triangles(400, 3);
  const TriangleBins bins(triangles, 2.5);
  EXPECT_GT(bins.bins_x() * bins.bins_y(), 1);
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> xy(-30, 30);
  for (int q = 0; q < 500; ++q) {
    const double x = xy(rng), y = xy(rng);
    const auto listed = bins.candidates(x, y);
    const std::set<std::uint32_t> set(listed.begin(), listed.end());
    EXPECT_EQ(set.size(), listed.size()) << "a triangle listed twice in one bin";
    for (std::uint32_t i = 0; i < triangles.size(); ++i) {
      if (box_distance2(triangles[i], x, y) == 0) {
        EXPECT_TRUE(set.count(i)) << "triangle " << i << " at " << x << ", " << y;
      }
    }
    EXPECT_TRUE(std::is_sorted(listed.begin(), listed.end(), [&](std::uint32_t a, std::uint32_t b) {
      return triangles[a].z_max > triangles[b].z_max;
    }));
  }
}

// The drop-cutter's pruning is sound only if every triangle within reach sits in a visited bin no farther from
// the query than the triangle's own box, and the bin's reported top is at least the triangle's top.
TEST(TriangleBins, BinsNearAQueryHoldEveryTriangleWithinReachAtNoGreaterDistanceAndInItsHomeBin) {
  const std::vector<DropTriangle> triangles = random_triangles(400, 5);
  const double reach = 2.5;
  const TriangleBins bins(triangles, reach);
  EXPECT_GT(bins.bins_x() * bins.bins_y(), 9);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> xy(-30, 30);
  for (int q = 0; q < 500; ++q) {
    const double x = xy(rng), y = xy(rng);
    std::vector<double> nearest_bin(triangles.size(), std::numeric_limits<double>::infinity());
    std::vector<std::vector<std::size_t>> bins_listing(triangles.size());
    int visits = 0;
    bins.for_each_bin_near(
        x, y, reach, [&](std::span<const std::uint32_t> items, double d2, double top, std::size_t bin) {
          ++visits;
          EXPECT_LE(d2, reach * reach);
          EXPECT_TRUE(std::is_sorted(items.begin(), items.end(), [&](std::uint32_t a, std::uint32_t b) {
            return triangles[a].z_max > triangles[b].z_max;
          }));
          for (const std::uint32_t i : items) {
            EXPECT_LE(triangles[i].z_max, top);
            nearest_bin[i] = std::min(nearest_bin[i], d2);
            bins_listing[i].push_back(bin);
          }
        });
    EXPECT_LE(visits, 49);
    for (std::uint32_t i = 0; i < triangles.size(); ++i) {
      const double d2 = box_distance2(triangles[i], x, y);
      if (d2 > reach * reach) continue;
      EXPECT_LE(nearest_bin[i], d2 + 1e-12)
          << "triangle " << i << " not in a bin as near as its box, query " << x << ", " << y;
      // Its home, the bin of its box's point nearest the query, is visited and lists it (solved once there).
      const double px = std::clamp(x, triangles[i].x_min, triangles[i].x_max);
      const double py = std::clamp(y, triangles[i].y_min, triangles[i].y_max);
      const BinCell home = bins.cell_at(px, py), query = bins.cell_at(x, y);
      const BinRange filed = bins.cells_of(box_of(triangles[i].v[0], triangles[i].v[1], triangles[i].v[2]));
      EXPECT_EQ(std::clamp(query.column, filed.x0, filed.x1), home.column);
      EXPECT_EQ(std::clamp(query.row, filed.y0, filed.y1), home.row);
      const std::size_t home_bin = static_cast<std::size_t>(home.row) * bins.bins_x() + home.column;
      EXPECT_EQ(std::count(bins_listing[i].begin(), bins_listing[i].end(), home_bin), 1)
          << "triangle " << i << " not visited in its home bin, query " << x << ", " << y;
    }
  }
}

TEST(TriangleBins, EmptySetAndPointsOutside) {
  const TriangleBins empty({}, 1);
  EXPECT_TRUE(empty.candidates(0, 0).empty());
  const std::vector<DropTriangle> one = {make_drop_triangle({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 0)};
  const TriangleBins bins(one, 1);
  EXPECT_EQ(bins.candidates(0.5, 0.5).size(), 1u);
  EXPECT_TRUE(bins.candidates(5, 5).empty());
  EXPECT_TRUE(bins.candidates(std::nan(""), 0).empty());
  EXPECT_EQ(bins.bounds_max_mm().x, 1);
}

}  // namespace
}  // namespace engine
