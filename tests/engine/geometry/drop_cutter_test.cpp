#include "engine/geometry/drop_cutter.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <thread>

#include "common/error.h"
#include "common/thread_limit.h"
#include "engine/mesh/height_field_mesh.h"

namespace engine {
namespace {

Vec3 closest_point_on_triangle(Vec3 p, Vec3 a, Vec3 b, Vec3 c) {
  // Ericson, Real-Time Collision Detection, 5.1.5: an oracle independent of the drop-cutter's kernel.
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + ab * (d1 / (d1 - d3));
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + ac * (d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const double denom = 1 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

double distance_to_mesh(const TriMesh& mesh, Vec3 p) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto f : mesh.faces()) {
    Vec3 v[3];
    int k = 0;
    for (const auto vh : mesh.fv_range(f)) {
      const auto q = mesh.point(vh);
      v[k++] = {q[0], q[1], q[2]};
    }
    best = std::min(best, distance(p, closest_point_on_triangle(p, v[0], v[1], v[2])));
  }
  return best;
}

TriMesh random_soup(int triangles, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> centre(-10, 10), offset(-3, 3), height(-2, 2);
  TriMesh mesh;
  for (int i = 0; i < triangles; ++i) {
    const double cx = centre(rng), cy = centre(rng), cz = height(rng);
    TriMesh::VertexHandle v[3];
    for (auto& vh : v) vh = mesh.add_vertex({cx + offset(rng), cy + offset(rng), cz + offset(rng)});
    if (i % 7 == 0) mesh.add_vertex({cx, cy, cz});  // unused vertex: must not matter
    mesh.add_face(v[0], v[1], v[2]);
  }
  return mesh;
}

TriMesh single_triangle(Vec3 a, Vec3 b, Vec3 c) {
  TriMesh mesh;
  mesh.add_face(mesh.add_vertex({a.x, a.y, a.z}), mesh.add_vertex({b.x, b.y, b.z}), mesh.add_vertex({c.x, c.y, c.z}));
  return mesh;
}

// The ball at the returned height touches the mesh and, lifted by any amount, is clear of it.
void expect_touching_not_penetrating(const TriMesh& mesh, double r, double x, double y, const DropResult& got) {
  ASSERT_TRUE(got.hit);
  const Vec3 centre{x, y, got.tip_z_mm + r};
  EXPECT_NEAR(distance_to_mesh(mesh, centre), r, 1e-9) << "at " << x << ", " << y;
  EXPECT_GT(distance_to_mesh(mesh, centre + Vec3{0, 0, 1e-6}), r) << "at " << x << ", " << y;
  EXPECT_NEAR(distance(centre, got.contact.position_mm), r, 1e-9);
}

TEST(DropCutter, InclinedPlaneRestsOnOffsetPlane) {
  const double a = 0.3, b = -0.2, c = 4, r = 3;
  GridSpec grid;
  grid.cells_x = grid.cells_y = 10;
  const TriMesh mesh = make_height_field_mesh([&](double x, double y) { return a * x + b * y + c; }, grid);
  const DropCutter cutter(mesh, r);
  for (double x = -40; x <= 40; x += 7.3)
    for (double y = -40; y <= 40; y += 6.1) {
      const DropResult got = cutter.drop(x, y);
      ASSERT_TRUE(got.hit);
      EXPECT_NEAR(got.tip_z_mm, a * x + b * y + c + r * (std::sqrt(1 + a * a + b * b) - 1), 1e-9);
      EXPECT_EQ(got.contact.contact, CCPoint::Contact::Facet);
    }
}

// The mesh's own height: linear over each facet (a coarse paraboloid, whose facets lie below the curve between
// its vertices), the highest of two facets stacked over one point, nothing off the mesh.
TEST(DropCutter, SurfaceHeightIsTheFacetsOwnNotTheCurveTheyApproximate) {
  GridSpec grid;
  grid.x_min_mm = grid.y_min_mm = 0;
  grid.x_max_mm = grid.y_max_mm = 4;
  grid.cells_x = grid.cells_y = 2;
  TriMesh mesh = make_height_field_mesh([](double x, double y) { return (x * x + y * y) / 4; }, grid);
  const DropCutter cutter(mesh, 1);
  EXPECT_NEAR(*cutter.surface_z_mm(2, 2), 2.0, 1e-12);  // a vertex
  EXPECT_NEAR(*cutter.surface_z_mm(1, 0), 0.5, 1e-12);  // mid-edge of (0,0)-(2,0): chord 0.5, curve 0.25
  for (const double y : {0.3, 1.1, 1.7}) {
    const double z = *cutter.surface_z_mm(0.5, y);
    EXPECT_GT(z, (0.25 + y * y) / 4) << y;  // the chord lies above a convex curve
  }
  EXPECT_FALSE(cutter.surface_z_mm(-0.1, 1).has_value());
  EXPECT_FALSE(cutter.surface_z_mm(1, 4.5).has_value());
  // A facet lifted over the corner (0..1, 0..1): it is the higher one there.
  mesh.add_face(mesh.add_vertex({0, 0, 9}), mesh.add_vertex({1, 0, 9}), mesh.add_vertex({0, 1, 9}));
  const DropCutter stacked(mesh, 1);
  EXPECT_NEAR(*stacked.surface_z_mm(0.2, 0.2), 9.0, 1e-12);
  EXPECT_LT(*stacked.surface_z_mm(0.9, 0.9), 9.0);
}

TEST(DropCutter, VertexAndEdgeContactsInClosedForm) {
  const double r = 2;
  // A horizontal ridge edge from (0,0,1) to (10,0,1) with faces falling away on both sides.
  TriMesh ridge;
  const auto p = ridge.add_vertex({0, 0, 1}), q = ridge.add_vertex({10, 0, 1});
  const auto s = ridge.add_vertex({5, -4, -5}), n = ridge.add_vertex({5, 4, -5});
  ridge.add_face(p, s, q);
  ridge.add_face(p, q, n);
  const DropCutter cutter(ridge, r);
  const DropResult edge = cutter.drop(5, 0.7);
  EXPECT_EQ(edge.contact.contact, CCPoint::Contact::Edge);
  EXPECT_NEAR(edge.tip_z_mm, 1 + std::sqrt(r * r - 0.49) - r, 1e-12);
  const DropResult vertex = cutter.drop(-1.2, 0.5);
  EXPECT_EQ(vertex.contact.contact, CCPoint::Contact::Vertex);
  EXPECT_NEAR(vertex.tip_z_mm, 1 + std::sqrt(r * r - 1.44 - 0.25) - r, 1e-12);
  EXPECT_FALSE(cutter.drop(-2.5, 0).hit);  // beyond the radius of every corner
}

TEST(DropCutter, SphereCapFollowsOffsetSphere) {
  // make_named_surface("dome") is a sphere of radius 80; a fine triangulation stays within its chord error.
  const TriMesh mesh = make_named_surface("dome", 100);
  const double r = 3, big_r = 80;
  const DropCutter cutter(mesh, r);
  const DropResult top = cutter.drop(0, 0);
  ASSERT_TRUE(top.hit);
  const double z_top = top.tip_z_mm;  // the apex: a centre at distance R + r from the sphere's centre
  for (double x = -30; x <= 30; x += 10)
    for (double y = -30; y <= 30; y += 10) {
      const DropResult got = cutter.drop(x, y);
      ASSERT_TRUE(got.hit);
      const double expected = z_top + r - (big_r + r) + std::sqrt((big_r + r) * (big_r + r) - x * x - y * y) - r;
      EXPECT_NEAR(got.tip_z_mm, expected, 0.01) << x << ", " << y;
      expect_touching_not_penetrating(mesh, r, x, y, got);
    }
}

TEST(DropCutter, ADeletedFaceIsLeftOutAsIfTheMeshHadNeverHadIt) {
  // Faces deleted without garbage collection take no slot: the index and every drop are those of the mesh
  // with the faces removed, and the contacts name the faces' own indices.
  TriMesh with_holes = make_named_surface("dome", 20);
  with_holes.request_face_status();
  with_holes.request_edge_status();
  with_holes.request_vertex_status();
  for (const int f : {0, 7, 200, 401}) with_holes.delete_face(TriMesh::FaceHandle(f), false);
  TriMesh collected = with_holes;
  collected.garbage_collection();
  const DropCutter cutter(with_holes, 3), reference(collected, 3);
  EXPECT_EQ(cutter.triangle_count(), with_holes.n_faces() - 4);
  EXPECT_EQ(cutter.triangle_count(), reference.triangle_count());
  std::size_t hits = 0;
  for (double x = -48; x <= 48; x += 3.7)
    for (double y = -48; y <= 48; y += 4.1) {
      const DropResult got = cutter.drop(x, y), want = reference.drop(x, y);
      ASSERT_EQ(got.hit, want.hit) << x << ", " << y;
      if (got.hit) {
        ++hits;
        EXPECT_DOUBLE_EQ(got.tip_z_mm, want.tip_z_mm) << x << ", " << y;
      }
      EXPECT_TRUE(!got.hit || (got.contact.face != 0 && got.contact.face != 7 && got.contact.face != 200 &&
                               got.contact.face != 401))
          << x << ", " << y;
    }
  EXPECT_GT(hits, 400u);  // the grid covers the part
}

TEST(DropCutter, MatchesBruteForceAndOracleOnRandomSoups) {
  for (std::uint32_t seed = 1; seed <= 4; ++seed) {
    const TriMesh mesh = random_soup(150, seed);
    for (double r : {0.5, 2.0, 6.0}) {
      const DropCutter cutter(mesh, r);
      std::mt19937 rng(seed * 31);
      std::uniform_real_distribution<double> xy(-16, 16);
      int hits = 0;
      for (int i = 0; i < 120; ++i) {
        const double x = xy(rng), y = xy(rng);
        const DropResult got = cutter.drop(x, y);
        const DropResult want = drop_brute_force(mesh, r, x, y);
        ASSERT_EQ(got.hit, want.hit) << "seed " << seed << " r " << r << " at " << x << ", " << y;
        if (!got.hit) continue;
        ++hits;
        EXPECT_NEAR(got.tip_z_mm, want.tip_z_mm, 1e-12);
        expect_touching_not_penetrating(mesh, r, x, y, got);
      }
      EXPECT_GT(hits, 40);
    }
  }
}

// The indexed drop against every triangle solved, at `random` points over the mesh and at each of `exact`
// (points on grid lines and corners, where bins and triangles tie).
void expect_matches_brute_force(const TriMesh& mesh, double radius_mm, int random, unsigned seed,
                                const std::vector<std::pair<double, double>>& exact) {
  const DropCutter cutter(mesh, radius_mm);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> xy(-55, 55);
  std::vector<std::pair<double, double>> points = exact;
  for (int i = 0; i < random; ++i) points.emplace_back(xy(rng), xy(rng));
  for (std::size_t k = 0; k < points.size(); ++k) {
    const auto [x, y] = points[k];
    const DropResult got = cutter.drop(x, y), want = drop_brute_force(mesh, radius_mm, x, y);
    ASSERT_EQ(got.hit, want.hit) << x << ", " << y;
    if (k < exact.size()) {
      ASSERT_TRUE(got.hit) << x << ", " << y;
    }
    if (got.hit) {
      EXPECT_NEAR(got.tip_z_mm, want.tip_z_mm, 1e-12) << x << ", " << y;
    }
  }
}

TEST(DropCutter, MatchesBruteForceOnGridLikeFreeForm) {
  std::vector<std::pair<double, double>> on_lines;
  for (double x = -50; x <= 50; x += 2.5) on_lines.emplace_back(x, 0);
  expect_matches_brute_force(make_named_surface("face", 40), 3, 300, 7, on_lines);
}

// Needles (25 x 0.25 mm, as a CAD export writes a flat or cylindrical region) are filed in many bins each and
// solved in one: the drops must still find every contact, on bin lines too.
TEST(DropCutter, MatchesBruteForceOnANeedleMesh) {
  std::vector<std::pair<double, double>> on_lines;
  for (double x = -50; x <= 50; x += 6.25)
    for (double y : {-25.0, 0.0, 12.5, 49.75}) on_lines.emplace_back(x, y);
  expect_matches_brute_force(make_named_surface("long-thin", 50), 4, 400, 3, on_lines);
}

// On a dense smooth mesh most bins near the contact are passed over by the plane above each bin's triangles,
// and on a noisy one that plane is loose: either way every drop, and every drop above a floor just under or
// over the answer, must be the brute force's.
TEST(DropCutter, MatchesBruteForceOnDenseSmoothAndNoisyMeshes) {
  for (const char* surface : {"dome", "scan"}) {
    const TriMesh mesh = make_named_surface(surface, 120);
    for (double r : {1.0, 4.0}) {
      const DropCutter cutter(mesh, r);
      std::mt19937 rng(11);
      std::uniform_real_distribution<double> xy(-52, 52);
      for (int i = 0; i < 120; ++i) {
        const double x = xy(rng), y = xy(rng);
        const DropResult got = cutter.drop(x, y), want = drop_brute_force(mesh, r, x, y);
        ASSERT_EQ(got.hit, want.hit) << surface << " r " << r << " at " << x << ", " << y;
        if (!want.hit) continue;
        EXPECT_NEAR(got.tip_z_mm, want.tip_z_mm, 1e-12) << surface << " r " << r << " at " << x << ", " << y;
        const DropResult under = cutter.drop_above(x, y, want.tip_z_mm - 1e-4);
        ASSERT_TRUE(under.hit) << surface << " r " << r << " at " << x << ", " << y;
        EXPECT_NEAR(under.tip_z_mm, want.tip_z_mm, 1e-12);
        EXPECT_FALSE(cutter.drop_above(x, y, want.tip_z_mm + 1e-7).hit) << surface << " at " << x << ", " << y;
      }
    }
  }
}

TEST(DropCutter, DropAboveFloorReportsOnlyHigherContacts) {
  const TriMesh mesh = make_named_surface("dome", 30);
  const DropCutter cutter(mesh, 2);
  const DropResult full = cutter.drop(3, 4);
  ASSERT_TRUE(full.hit);
  const DropResult above_low = cutter.drop_above(3, 4, full.tip_z_mm - 1);
  ASSERT_TRUE(above_low.hit);
  EXPECT_DOUBLE_EQ(above_low.tip_z_mm, full.tip_z_mm);
  EXPECT_FALSE(cutter.drop_above(3, 4, full.tip_z_mm + 1e-6).hit);
}

TEST(DropCutter, ConcurrentDropsAgreeWithSerialOnes) {
  const TriMesh mesh = make_named_surface("saddle", 30);
  const DropCutter cutter(mesh, 3);
  std::vector<double> serial(400), parallel(400);
  auto point = [](int i) { return std::pair{-50 + (i % 20) * 5.1, -50 + (i / 20) * 5.2}; };
  for (int i = 0; i < 400; ++i) serial[i] = cutter.drop(point(i).first, point(i).second).tip_z_mm;
  std::thread a([&] {
    for (int i = 0; i < 400; i += 2) parallel[i] = cutter.drop(point(i).first, point(i).second).tip_z_mm;
  });
  std::thread b([&] {
    for (int i = 1; i < 400; i += 2) parallel[i] = cutter.drop(point(i).first, point(i).second).tip_z_mm;
  });
  a.join();
  b.join();
  EXPECT_EQ(serial, parallel);
}

TEST(DropCutter, GridInParallelEqualsSingleDrops) {
  const common::ThreadLimit three(3);
  const TriMesh mesh = make_named_surface("two-areas", 20);
  const DropCutter cutter(mesh, 2.5);
  std::vector<double> xs, ys;
  for (double x = -52; x <= 52; x += 3.7) xs.push_back(x);
  for (double y = -51; y <= 51; y += 4.1) ys.push_back(y);
  const LargeBuffer<DropResult> grid = drop_grid(cutter, xs, ys);
  ASSERT_EQ(grid.size(), xs.size() * ys.size());
  int misses = 0;
  for (std::size_t j = 0; j < ys.size(); ++j)
    for (std::size_t i = 0; i < xs.size(); ++i) {
      const DropResult one = cutter.drop(xs[i], ys[j]);
      const DropResult& got = grid[j * xs.size() + i];
      ASSERT_EQ(got.hit, one.hit);
      misses += got.hit ? 0 : 1;
      if (got.hit) {
        EXPECT_EQ(got.tip_z_mm, one.tip_z_mm);
      }
    }
  EXPECT_GT(misses, 0);  // the gap between the two areas and the margins
}

TEST(DropCutter, RejectsNonPositiveRadiusAndMissesOutside) {
  const TriMesh mesh = single_triangle({0, 0, 0}, {1, 0, 0}, {0, 1, 0});
  EXPECT_THROW(DropCutter(mesh, 0), common::InputError);
  EXPECT_THROW(DropCutter(mesh, std::nan("")), common::InputError);
  const DropCutter cutter(mesh, 1);
  EXPECT_FALSE(cutter.drop(5, 5).hit);
  EXPECT_FALSE(cutter.drop(std::nan(""), 0).hit);
  EXPECT_TRUE(cutter.drop(0.2, 0.2).hit);
  EXPECT_NEAR(cutter.drop(0.2, 0.2).tip_z_mm, 0, 1e-12);
}

}  // namespace
}  // namespace engine
