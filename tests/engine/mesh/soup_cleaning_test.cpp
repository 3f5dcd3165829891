#include "engine/mesh/soup_cleaning.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>
#include <vector>

namespace engine {
namespace {

// Points in clusters on a 0.1 mm grid of centres: the points of a cluster lie within 0.9e-3 mm of each other
// (welded at 1e-3), clusters are 0.1 mm apart. Triangles over them, with repeats in other corner orders.
TriangleSoup clustered_soup(std::uint32_t seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> offset(-0.3e-3, 0.3e-3);
  TriangleSoup soup;
  for (int c = 0; c < 300; ++c) {
    const Vec3 centre{0.1 * (c % 20), 0.1 * (c / 20), 0.01 * (c % 3)};
    const int copies = 1 + static_cast<int>(random() % 3);
    for (int k = 0; k < copies; ++k) soup.points_mm.push_back(centre + Vec3{offset(random), offset(random), 0});
  }
  std::shuffle(soup.points_mm.begin(), soup.points_mm.end(), random);
  const auto n = static_cast<std::int64_t>(soup.points_mm.size());
  for (int t = 0; t < 600; ++t) {
    std::array<std::int64_t, 3> tri{static_cast<std::int64_t>(random() % n), static_cast<std::int64_t>(random() % n),
                                    static_cast<std::int64_t>(random() % n)};
    soup.triangles.push_back(tri);
    if (t % 7 == 0) soup.triangles.push_back({tri[1], tri[2], tri[0]});  // same corners: a duplicate
  }
  return soup;
}

// The documented cleaning by brute force: each point joins the first earlier point within tolerance that
// joined nobody; triangles with a repeated corner or a sliver are degenerate; a triangle repeating an earlier
// kept one's corners is a duplicate; points renumbered in order of first use.
struct Reference {
  std::vector<Vec3> points;
  std::vector<std::array<std::int64_t, 3>> triangles;
  std::int64_t degenerate = 0, duplicates = 0, welded = 0;
};

Reference reference_clean(const TriangleSoup& soup, double tolerance_mm) {
  const std::size_t n = soup.points_mm.size();
  std::vector<std::int64_t> representative(n);
  for (std::size_t i = 0; i < n; ++i) {
    representative[i] = static_cast<std::int64_t>(i);
    for (std::size_t j = 0; j < i; ++j)
      if (representative[j] == static_cast<std::int64_t>(j) &&
          distance(soup.points_mm[i], soup.points_mm[j]) <= tolerance_mm) {
        representative[i] = static_cast<std::int64_t>(j);
        break;
      }
  }
  Reference out;
  std::set<std::array<std::int64_t, 3>> seen;
  std::vector<std::int64_t> renumber(n, -1);
  for (auto t : soup.triangles) {
    for (auto& c : t) c = representative[static_cast<std::size_t>(c)];
    const Vec3 a = soup.points_mm[t[0]], b = soup.points_mm[t[1]], c = soup.points_mm[t[2]];
    const double longest = std::max({distance(a, b), distance(b, c), distance(c, a)});
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2] || longest == 0 ||
        (b - a).cross(c - a).norm() / longest <= std::max(tolerance_mm, 1e-15 * longest)) {
      ++out.degenerate;
      continue;
    }
    auto key = t;
    std::sort(key.begin(), key.end());
    if (!seen.insert(key).second) {
      ++out.duplicates;
      continue;
    }
    for (auto& corner : t) {
      auto& slot = renumber[static_cast<std::size_t>(corner)];
      if (slot < 0) slot = static_cast<std::int64_t>(out.points.size()), out.points.push_back(soup.points_mm[corner]);
      corner = slot;
    }
    out.triangles.push_back(t);
  }
  for (std::size_t i = 0; i < n; ++i)
    if (representative[i] != static_cast<std::int64_t>(i) && renumber[static_cast<std::size_t>(representative[i])] >= 0)
      ++out.welded;
  return out;
}

TEST(SoupCleaning, AgreesWithTheBruteForceWeldAndDuplicateCheck) {
  for (std::uint32_t seed = 1; seed <= 6; ++seed) {
    TriangleSoup soup = clustered_soup(seed);
    const Reference expected = reference_clean(soup, 1e-3);
    const CleaningResult result = clean_soup(soup, 1e-3);
    EXPECT_GT(expected.welded, 100) << "seed " << seed;  // the clusters really weld
    EXPECT_GT(expected.duplicates, 50) << "seed " << seed;
    EXPECT_EQ(result.welded_vertices, expected.welded) << "seed " << seed;
    EXPECT_EQ(result.degenerate_dropped, expected.degenerate) << "seed " << seed;
    EXPECT_EQ(result.duplicates_dropped, expected.duplicates) << "seed " << seed;
    ASSERT_EQ(soup.triangles.size(), expected.triangles.size()) << "seed " << seed;
    for (std::size_t t = 0; t < soup.triangles.size(); ++t) ASSERT_EQ(soup.triangles[t], expected.triangles[t]);
    ASSERT_EQ(soup.points_mm.size(), expected.points.size());
    for (std::size_t i = 0; i < soup.points_mm.size(); ++i) ASSERT_EQ(soup.points_mm[i].x, expected.points[i].x);
  }
}

}  // namespace
}  // namespace engine
