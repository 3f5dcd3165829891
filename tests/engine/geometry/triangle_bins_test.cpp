#include "engine/geometry/triangle_bins.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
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

TEST(TriangleBins, ListsEveryTriangleWithinReachHighestFirst) {
  const std::vector<DropTriangle> triangles = random_triangles(400, 3);
  const double reach = 2.5;
  const TriangleBins bins(triangles, reach);
  EXPECT_GT(bins.bins_x() * bins.bins_y(), 1);
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> xy(-30, 30);
  for (int q = 0; q < 500; ++q) {
    const double x = xy(rng), y = xy(rng);
    const auto listed = bins.candidates(x, y);
    const std::set<std::uint32_t> set(listed.begin(), listed.end());
    EXPECT_EQ(set.size(), listed.size()) << "a triangle listed twice";
    for (std::uint32_t i = 0; i < triangles.size(); ++i) {
      const DropTriangle& t = triangles[i];
      const bool within = x >= t.x_min - reach && x <= t.x_max + reach && y >= t.y_min - reach && y <= t.y_max + reach;
      if (within) {
        EXPECT_TRUE(set.count(i)) << "triangle " << i << " missing at " << x << ", " << y;
      }
    }
    EXPECT_TRUE(std::is_sorted(listed.begin(), listed.end(), [&](std::uint32_t a, std::uint32_t b) {
      return triangles[a].z_max > triangles[b].z_max;
    }));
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
