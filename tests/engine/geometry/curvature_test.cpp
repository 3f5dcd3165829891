#include "engine/geometry/curvature.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "common/error.h"
#include "engine/geometry/path_interval.h"
#include "engine/geometry/vertex_normals.h"
#include "engine/mesh/height_field_mesh.h"

namespace {

using engine::TriMesh;

// Sorted signed radii of the vertices that pass `keep`.
std::vector<double> radii(const TriMesh& mesh, bool boundary) {
  const auto normals = engine::angle_weighted_normals(mesh);
  const auto curvature = engine::mean_curvature_per_mm(mesh, normals);
  std::vector<double> out;
  for (const auto v : mesh.vertices()) {
    if (mesh.is_boundary(v) == boundary) out.push_back(engine::curvature_radius_mm(curvature[v.idx()]));
  }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(VertexNormals, DomeNormalsPointAwayFromTheSphereCentre) {
  const TriMesh mesh = engine::make_named_surface("dome", 20);
  const auto normals = engine::angle_weighted_normals(mesh);
  for (const auto v : mesh.vertices()) {
    OpenMesh::Vec3d radial = mesh.point(v) - OpenMesh::Vec3d(0, 0, -80);
    radial.normalize();
    if (!mesh.is_boundary(v)) {
      EXPECT_GT(OpenMesh::dot(normals[v.idx()], radial), std::cos(0.01));
    }
    EXPECT_NEAR(normals[v.idx()].norm(), 1, 1e-12);
  }
}

TEST(VertexNormals, AngleWeightingIgnoresHowAFanIsSplit) {
  // Apex at the origin; one side of the fan split into many slivers must not tilt the normal towards it.
  TriMesh mesh;
  const auto apex = mesh.add_vertex({0, 0, 0});
  std::vector<TriMesh::VertexHandle> ring;
  ring.push_back(mesh.add_vertex({1, 0, 0}));  // face 1: in plane z = 0
  for (int i = 0; i <= 10; ++i) {              // faces 2..: plane z = -y (tilted), split into 10 slivers
    const double x = 1.0 - 2.0 * i / 10;
    ring.push_back(mesh.add_vertex({x, 1, -1}));
  }
  mesh.add_face(apex, ring[0], ring[1]);
  for (std::size_t i = 1; i + 1 < ring.size(); ++i) mesh.add_face(apex, ring[i], ring[i + 1]);
  const auto normals = engine::angle_weighted_normals(mesh);
  TriMesh coarse;
  const auto a = coarse.add_vertex({0, 0, 0}), b = coarse.add_vertex({1, 0, 0});
  const auto c = coarse.add_vertex({1, 1, -1}), d = coarse.add_vertex({-1, 1, -1});
  coarse.add_face(a, b, c);
  coarse.add_face(a, c, d);
  const auto coarse_normals = engine::angle_weighted_normals(coarse);
  EXPECT_NEAR((normals[0] - coarse_normals[0]).norm(), 0, 1e-9);
}

TEST(Curvature, DomeIsConvexWithItsSphereRadius) {
  const TriMesh mesh = engine::make_named_surface("dome", 30);
  for (const bool boundary : {false, true}) {
    const auto r = radii(mesh, boundary);
    ASSERT_FALSE(r.empty());
    EXPECT_GT(r.front(), 0) << boundary;
    EXPECT_NEAR(r[r.size() / 2], 80, 80 * 0.02) << boundary;
    EXPECT_NEAR(r.front(), 80, 80 * (boundary ? 0.15 : 0.05)) << boundary;
    EXPECT_NEAR(r.back(), 80, 80 * (boundary ? 0.15 : 0.05)) << boundary;
  }
}

TEST(Curvature, BowlIsConcaveWithNegativeRadius) {
  const auto r = radii(engine::make_named_surface("bowl", 30), false);
  EXPECT_LT(r.back(), 0);
  EXPECT_NEAR(r[r.size() / 2], -80, 80 * 0.02);
}

TEST(Curvature, SaddleHasNearZeroMeanCurvature) {
  // z = (x^2 - y^2) / 160: principal curvatures +-1/80 at the centre, mean 0; |H| stays small everywhere.
  const TriMesh mesh = engine::make_named_surface("saddle", 30);
  const auto normals = engine::angle_weighted_normals(mesh);
  const auto curvature = engine::mean_curvature_per_mm(mesh, normals);
  for (const auto v : mesh.vertices()) {
    const auto p = mesh.point(v);
    if (std::hypot(p[0], p[1]) < 15) {
      EXPECT_LT(std::abs(curvature[v.idx()]), 0.1 / 80) << p;
    }
  }
}

TEST(Curvature, RobustOnObtuseJitteredAndLongThinTriangles) {
  for (const char* name : {"jittered", "long-thin"}) {
    const auto r = radii(engine::make_named_surface(name, 30), false);
    ASSERT_FALSE(r.empty());
    EXPECT_NEAR(r[r.size() / 2], 80, 80 * 0.05) << name;
    EXPECT_GT(r[r.size() / 20], 0) << name;  // 95 % convex despite the noise
  }
}

TEST(Curvature, FlatIsInfiniteRadius) {
  engine::GridSpec grid;
  grid.cells_x = grid.cells_y = 5;
  const TriMesh mesh = engine::make_height_field_mesh([](double x, double y) { return 0.3 * x + 0.1 * y; }, grid);
  for (const double radius : radii(mesh, false)) EXPECT_GT(std::abs(radius), 1e9);
  for (const double radius : radii(mesh, true)) EXPECT_GT(std::abs(radius), 1e9);
}

}  // namespace

namespace {

// Interior principal curvatures of `mesh` within `radius_mm` of the origin (away from the boundary's effect).
std::vector<engine::PrincipalCurvatures> central_principal(const TriMesh& mesh, double radius_mm, double patch_mm = 0) {
  const auto normals = engine::angle_weighted_normals(mesh);
  const auto k = engine::principal_curvatures_per_mm(mesh, normals, patch_mm);
  std::vector<engine::PrincipalCurvatures> out;
  for (const auto v : mesh.vertices()) {
    const auto p = mesh.point(v);
    if (!mesh.is_boundary(v) && std::hypot(p[0], p[1]) < radius_mm) out.push_back(k[v.idx()]);
  }
  return out;
}

TEST(PrincipalCurvature, DomeIsUmbilicBothDirectionsHaveItsRadius) {
  const auto ks = central_principal(engine::make_named_surface("dome", 30), 30);
  ASSERT_GT(ks.size(), 50u);
  for (const auto& k : ks) {
    EXPECT_NEAR(1 / k.most_convex_per_mm, 80, 80 * 0.05);
    EXPECT_NEAR(1 / k.most_concave_per_mm, 80, 80 * 0.05);
  }
}

TEST(PrincipalCurvature, SaddleBendsOneWayConvexAndTheOtherConcave) {
  // z = (x^2 - y^2) / 160: +-1/80 at the centre, where Eq. 1's mean is 0 and would call it flat.
  const auto ks = central_principal(engine::make_named_surface("saddle", 40), 8);
  ASSERT_GT(ks.size(), 5u);
  for (const auto& k : ks) {
    EXPECT_NEAR(k.most_convex_per_mm, 1.0 / 80, 0.1 / 80);
    EXPECT_NEAR(k.most_concave_per_mm, -1.0 / 80, 0.1 / 80);
  }
}

TEST(PrincipalCurvature, CylinderHasItsRadiusAcrossAndNoneAlong) {
  // A convex cylinder of radius 30 along y: k_max = 1/30, k_min = 0; the mean (1/60) understates k_max twice.
  engine::GridSpec grid;
  grid.x_min_mm = grid.y_min_mm = -20;
  grid.x_max_mm = grid.y_max_mm = 20;
  grid.cells_x = grid.cells_y = 40;
  const TriMesh mesh = engine::make_height_field_mesh([](double x, double) { return std::sqrt(900 - x * x); }, grid);
  const auto ks = central_principal(mesh, 10);
  ASSERT_GT(ks.size(), 50u);
  const auto normals = engine::angle_weighted_normals(mesh);
  const auto mean = engine::mean_curvature_per_mm(mesh, normals);
  EXPECT_NEAR(mean[mesh.n_vertices() / 2], 1.0 / 60, 0.05 / 60);
  for (const auto& k : ks) {
    EXPECT_NEAR(k.most_convex_per_mm, 1.0 / 30, 0.05 / 30);
    EXPECT_NEAR(k.most_concave_per_mm, 0, 0.05 / 30);
  }
}

// Sorted path intervals (r 4, h 0.05) by the most convex curvature of `ks`.
std::vector<double> intervals_mm(const std::vector<engine::PrincipalCurvatures>& ks) {
  std::vector<double> out;
  for (const auto& k : ks)
    out.push_back(engine::path_interval_mm(4, 0.05, engine::curvature_radius_mm(k.most_convex_per_mm),
                                           engine::IntervalModel::exact_eq2));
  std::sort(out.begin(), out.end());
  return out;
}

TEST(PrincipalCurvature, APatchAnIntervalWideSeesThroughAScansNoise) {
  // The dome as a scanner gives it (0.5 mm triangles, 0.01 mm of noise): vertex by vertex the noise reads as
  // bends of a few mm, which shrink the interval (r 4, h 0.05) by 15 % or more at one vertex in 20 (by 60 %
  // at the worst); over a patch one flat interval wide (1.26 mm) 95 % get within 8 % of the sphere's.
  const TriMesh scan = engine::make_named_surface("scan", 200);
  const auto own_ring = intervals_mm(central_principal(scan, 40));
  const auto patch = intervals_mm(central_principal(scan, 40, 1.26));
  ASSERT_GT(patch.size(), 1000u);
  const double sphere = engine::path_interval_mm(4, 0.05, 80, engine::IntervalModel::exact_eq2);
  EXPECT_LT(own_ring[own_ring.size() / 20], 0.85 * sphere);  // the noise
  EXPECT_GT(patch[patch.size() / 20], 0.92 * sphere);
  EXPECT_GT(patch[patch.size() / 2], 0.97 * sphere);
}

TEST(PrincipalCurvature, APatchKeepsSmoothBends) {
  // A dome and a saddle at 0.5 mm and a cylinder of radius 10 at 0.25 mm, judged over 1.26 mm: as vertex by vertex.
  for (const auto& k : central_principal(engine::make_named_surface("dome", 200), 40, 1.26)) {
    EXPECT_NEAR(1 / k.most_convex_per_mm, 80, 80 * 0.05);
    EXPECT_NEAR(1 / k.most_concave_per_mm, 80, 80 * 0.05);
  }
  for (const auto& k : central_principal(engine::make_named_surface("saddle", 200), 8, 1.26)) {
    EXPECT_NEAR(k.most_convex_per_mm, 1.0 / 80, 0.1 / 80);
    EXPECT_NEAR(k.most_concave_per_mm, -1.0 / 80, 0.1 / 80);
  }
  engine::GridSpec grid;
  grid.x_min_mm = grid.y_min_mm = -9;
  grid.x_max_mm = grid.y_max_mm = 9;
  grid.cells_x = grid.cells_y = 72;
  const TriMesh cylinder =
      engine::make_height_field_mesh([](double x, double) { return std::sqrt(100 - x * x); }, grid);
  const auto ks = central_principal(cylinder, 5, 1.26);
  ASSERT_GT(ks.size(), 100u);
  for (const auto& k : ks) {
    EXPECT_NEAR(k.most_convex_per_mm, 1.0 / 10, 0.05 / 10);
    EXPECT_NEAR(k.most_concave_per_mm, 0, 0.05 / 10);
  }
}

TEST(PrincipalCurvature, MeasureNamesRoundTripAndAnUnknownOneIsRefused) {
  for (const auto m : {engine::CurvatureMeasure::principal, engine::CurvatureMeasure::mean})
    EXPECT_EQ(engine::parse_curvature_measure(engine::curvature_measure_name(m)), m);
  try {
    engine::parse_curvature_measure("gauss");
    FAIL() << "an unknown measure was accepted";
  } catch (const common::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'gauss'"), std::string::npos) << e.what();
  }
}

}  // namespace
