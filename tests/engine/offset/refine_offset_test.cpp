#include "engine/offset/refine_offset.h"

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <gtest/gtest.h>

#include <cmath>

#include "common/error.h"
#include "engine/mesh/height_field_mesh.h"
#include "engine/offset/offset_vertices.h"
#include "engine/offset/sphere_locator.h"
#include "support/temp_dir.h"

namespace {

using engine::RefineMode;
using engine::RefineOptions;

RefineOptions paper_options(double radius_mm, double scallop_mm) {
  RefineOptions options;
  options.radius_mm = radius_mm;
  options.scallop_mm = scallop_mm;
  options.mode = RefineMode::paper;
  options.coarsen = false;
  return options;
}

const engine::CutterLocator* const kNoLocator = nullptr;

TEST(RefineOffset, OffsetVerticesAreBallCentresAlongTheNormal) {
  const engine::TriMesh design = engine::make_named_surface("dome", 10);
  const auto intervals = engine::compute_vertex_intervals(design, 4, 0.05, engine::IntervalModel::exact_eq2);
  const auto list = engine::offset_design_mesh(design, intervals, 4);
  ASSERT_EQ(list.vertex_count(), design.n_vertices());
  ASSERT_EQ(list.triangles.size(), design.n_faces());
  for (const auto v : design.vertices()) {
    const auto offset = list.cl_points[v.idx()] - design.point(v);
    EXPECT_NEAR(offset.norm(), 4, 1e-12);
    EXPECT_NEAR(OpenMesh::dot(offset / 4, intervals.normals[v.idx()]), 1, 1e-12);
    EXPECT_EQ(list.contacts[v.idx()], design.point(v));
  }
  EXPECT_EQ(engine::tool_tip({1, 2, 3}, 4), (engine::Vec3{1, 2, -1}));
}

TEST(RefineOffset, PaperModeMeetsTheIntervalOnEveryNamedSurface) {
  for (const std::string& name : engine::named_surfaces()) {
    SCOPED_TRACE(name);
    const engine::TriMesh design = engine::make_named_surface(name, 12);
    const auto refined = engine::refine_offset_mesh(design, paper_options(4, 0.05), kNoLocator);
    const auto& stats = refined.stats;
    EXPECT_EQ(stats.triangles_in, design.n_faces());
    EXPECT_GT(stats.offset_vertices, design.n_vertices());  // cells of ~8 mm are far above L ~ 1.2 mm
    EXPECT_LE(stats.max_edge_over_interval, 1.0);
    EXPECT_LE(stats.p99_edge_over_interval, 1.0);
    EXPECT_EQ(stats.long_edges_left, 0u);
    EXPECT_GT(stats.median_edge_over_interval, 0.25);
    EXPECT_EQ(refined.vertex_data.size(), refined.offset_mesh.n_vertices());
    EXPECT_GT(stats.min_interval_mm, 0.5);
    EXPECT_GT(stats.peak_memory_mb, 0);
  }
}

TEST(RefineOffset, ConcaveEdgesAreBoundByContactDistanceNotClLength) {
  // Bowl R = -80 with a ball of r = 40: CL edges span contact points twice their length, so a CL edge must stay
  // under about L (|R| - r) / |R| = L / 2. Judging the raw CL length against L would allow twice that.
  const engine::TriMesh design = engine::make_named_surface("bowl", 12);
  const auto refined = engine::refine_offset_mesh(design, paper_options(40, 0.05), kNoLocator);
  const auto& mesh = refined.offset_mesh;
  std::vector<double> cl_over_interval;
  for (const auto edge : mesh.edges()) {
    const auto h = mesh.halfedge_handle(edge, 0);
    const auto a = mesh.from_vertex_handle(h), b = mesh.to_vertex_handle(h);
    const double interval =
        std::min(refined.vertex_data[a.idx()].interval_mm, refined.vertex_data[b.idx()].interval_mm);
    cl_over_interval.push_back((mesh.point(a) - mesh.point(b)).norm() / interval);
  }
  std::sort(cl_over_interval.begin(), cl_over_interval.end());
  EXPECT_LT(cl_over_interval[cl_over_interval.size() * 95 / 100], 0.6);  // ~0.55 at the estimated R = -88
  EXPECT_LT(cl_over_interval.back(), 0.8);  // the worst are at the rim's corners, where normals are one-sided
  EXPECT_GT(cl_over_interval[cl_over_interval.size() / 2], 0.15);
  EXPECT_LE(refined.stats.max_edge_over_interval, 1.0);
}

TEST(RefineOffset, ConcaveRegionsTighterThanTheBallAreFlagged) {
  const engine::TriMesh design = engine::make_named_surface("bowl", 12);
  EXPECT_EQ(engine::refine_offset_mesh(design, paper_options(4, 0.05), kNoLocator).stats.concave_flags, 0u);
  const auto tight = engine::refine_offset_mesh(design, paper_options(100, 0.05), kNoLocator);
  EXPECT_EQ(tight.stats.concave_flags, design.n_vertices());
  EXPECT_TRUE(tight.vertex_data.back().concave_unreachable);
}

TEST(RefineOffset, ExactModePutsEveryVertexOnTheLocatorAndReportsPaperDistance) {
  const engine::TriMesh design = engine::make_named_surface("dome", 12);
  const engine_test::SphereLocator locator(-80, 80, 4, true);
  RefineOptions options = paper_options(4, 0.05);
  options.mode = RefineMode::exact;
  const auto refined = engine::refine_offset_mesh(design, options, &locator);
  EXPECT_GT(refined.stats.paper_vs_exact_max_mm, 1e-4);  // the polyhedral normals are not the sphere's
  EXPECT_EQ(refined.stats.paper_vs_exact_max_mm, refined.stats.offset_vs_exact_max_mm);
  EXPECT_LT(refined.stats.offset_vs_exact_max_mm, 0.1);  // vertex + r n: off by the one-sided rim normals
  EXPECT_LE(refined.stats.max_edge_over_interval, 1.0);
  EXPECT_EQ(refined.stats.long_edges_left, 0u);
  for (const auto v : refined.offset_mesh.vertices()) {
    const auto p = refined.offset_mesh.point(v);
    const auto exact = locator.locate(p[0], p[1]);
    ASSERT_TRUE(exact);
    EXPECT_NEAR(p[2], exact->cl_point.z, 1e-9);
    EXPECT_NEAR(engine::distance(refined.vertex_data[v.idx()].contact, exact->contact), 0, 1e-9);
  }
}

TEST(RefineOffset, PaperModeWithALocatorReportsItsDistanceFromExactButKeepsItsPositions) {
  const engine::TriMesh design = engine::make_named_surface("dome", 12);
  const engine_test::SphereLocator locator(-80, 80, 4, true);
  const auto without = engine::refine_offset_mesh(design, paper_options(4, 0.05), kNoLocator);
  const auto with = engine::refine_offset_mesh(design, paper_options(4, 0.05), &locator);
  EXPECT_EQ(without.stats.paper_vs_exact_max_mm, 0);
  EXPECT_GT(with.stats.paper_vs_exact_max_mm, 0.01);  // Loop's smoothing of the coarse steep rim
  EXPECT_LT(with.stats.paper_vs_exact_max_mm, 3.0);
  ASSERT_EQ(with.offset_mesh.n_vertices(), without.offset_mesh.n_vertices());
  for (const auto v : with.offset_mesh.vertices()) {
    EXPECT_EQ(with.offset_mesh.point(v), without.offset_mesh.point(v));
  }
}

TEST(RefineOffset, ExactModeOnTheBowl) {
  const engine::TriMesh design = engine::make_named_surface("bowl", 12);
  const engine_test::SphereLocator locator(80, 80, 4, false);
  RefineOptions options = paper_options(4, 0.05);
  options.mode = RefineMode::exact;
  const auto refined = engine::refine_offset_mesh(design, options, &locator);
  EXPECT_LE(refined.stats.max_edge_over_interval, 1.0);
  EXPECT_EQ(refined.stats.unreachable_vertices, 0u);
}

TEST(RefineOffset, CoarsensADenseMeshTowardsTheInterval) {
  const engine::TriMesh design = engine::make_named_surface("dome", 100);  // 1 mm cells, L ~ 3.9 mm
  RefineOptions options = paper_options(4, 0.5);
  const auto dense = engine::refine_offset_mesh(design, options, kNoLocator);
  options.coarsen = true;
  const auto coarse = engine::refine_offset_mesh(design, options, kNoLocator);
  EXPECT_LT(dense.stats.median_edge_over_interval, 0.4);
  EXPECT_GT(coarse.stats.vertices_removed, design.n_vertices() / 2);
  EXPECT_LT(coarse.stats.offset_vertices * 3, dense.stats.offset_vertices);
  EXPECT_GT(coarse.stats.median_edge_over_interval, 0.45);
  EXPECT_LE(coarse.stats.max_edge_over_interval, 1.0);
  // The outline is kept: the CL points' XY extent is unchanged.
  const auto extent = [](const engine::TriMesh& mesh) {
    OpenMesh::Vec3d lo(1e9, 1e9, 1e9), hi(-1e9, -1e9, -1e9);
    for (const auto v : mesh.vertices()) {
      lo.minimize(mesh.point(v));
      hi.maximize(mesh.point(v));
    }
    return std::array<double, 4>{lo[0], lo[1], hi[0], hi[1]};
  };
  const auto a = extent(dense.offset_mesh), b = extent(coarse.offset_mesh);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(a[i], b[i], 1e-9);
}

TEST(RefineOffset, RejectsBadInputWithInputError) {
  const engine::TriMesh design = engine::make_named_surface("dome", 12);
  EXPECT_THROW(engine::refine_offset_mesh(design, paper_options(0, 0.05), kNoLocator), common::InputError);
  EXPECT_THROW(engine::refine_offset_mesh(design, paper_options(-4, 0.05), kNoLocator), common::InputError);
  EXPECT_THROW(engine::refine_offset_mesh(design, paper_options(4, 0), kNoLocator), common::InputError);
  EXPECT_THROW(engine::refine_offset_mesh(design, paper_options(4, 4.5), kNoLocator), common::InputError);
  EXPECT_THROW(engine::refine_offset_mesh(design, paper_options(4, std::nan("")), kNoLocator), common::InputError);
  RefineOptions exact = paper_options(4, 0.05);
  exact.mode = RefineMode::exact;
  EXPECT_THROW(engine::refine_offset_mesh(design, exact, kNoLocator), common::InputError);
  EXPECT_THROW(engine::refine_offset_mesh(engine::TriMesh(), paper_options(4, 0.05), kNoLocator), common::InputError);
  RefineOptions limited = paper_options(4, 0.05);
  limited.vertex_limit = 1000;
  try {
    engine::refine_offset_mesh(design, limited, kNoLocator);
    FAIL() << "no error";
  } catch (const common::InputError& error) {
    EXPECT_NE(std::string(error.what()).find("vertex_limit"), std::string::npos);
  }
  EXPECT_THROW(engine::parse_refine_mode("fast"), common::InputError);
  EXPECT_EQ(engine::parse_refine_mode("paper"), RefineMode::paper);
}

TEST(RefineOffset, ExportsPlyAndStatsJson) {
  const engine::TriMesh design = engine::make_named_surface("saddle", 8);
  const auto refined = engine::refine_offset_mesh(design, paper_options(4, 0.05), kNoLocator);
  test_support::TempDir dir;
  const auto path = dir.path() / "offset.ply";
  engine::export_offset_ply(refined, path);
  engine::TriMesh back;
  ASSERT_TRUE(OpenMesh::IO::read_mesh(back, path.string()));
  EXPECT_EQ(back.n_vertices(), refined.offset_mesh.n_vertices());
  EXPECT_EQ(back.n_faces(), refined.offset_mesh.n_faces());
  const std::string json = engine::refine_stats_json(refined.stats);
  for (const char* key : {"\"triangles_in\":", "\"p99_edge_over_interval\":", "\"peak_memory_mb\":",
                          "\"paper_vs_exact_max_mm\":", "\"concave_flags\":"}) {
    EXPECT_NE(json.find(key), std::string::npos) << key;
  }
  EXPECT_THROW(engine::export_offset_ply(refined, dir.path() / "missing" / "x.ply"), common::RuntimeError);
}

}  // namespace
