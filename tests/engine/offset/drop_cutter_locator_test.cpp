#include "engine/offset/drop_cutter_locator.h"

#include <gtest/gtest.h>

#include "common/error.h"
#include "engine/mesh/height_field_mesh.h"
#include "engine/offset/refine_offset.h"
#include "engine/geometry/drop_cutter.h"

namespace {

// Exact-mode refinement of `design` for a ball of radius 4 and a scallop of 0.05 mm.
engine::RefinedOffset refine_exact(const engine::TriMesh& design, const engine::DropCutter& drop_cutter, bool coarsen) {
  engine::RefineOptions options;
  options.radius_mm = 4;
  options.scallop_mm = 0.05;
  options.coarsen = coarsen;
  return engine::refine_offset_mesh(design, options, &drop_cutter);
}

TEST(DropCutterLocator, ExactModeWithTheRealDropCutterLeavesNoGougingClPoint) {
  for (const char* name : {"dome", "bowl", "face", "two-areas"}) {
    SCOPED_TRACE(name);
    const engine::TriMesh design = engine::make_named_surface(name, 12);
    const engine::DropCutter drop_cutter(design, 4);
    const auto refined = refine_exact(design, drop_cutter, false);
    EXPECT_LE(refined.stats.p99_edge_over_interval, 1.0);
    if (std::string(name) == "face") {
      // The coarse face has creases the ball bridges: a handful of edges there may stay long (reported).
      EXPECT_LT(refined.stats.long_edges_left * 1000, refined.stats.offset_edges);
    } else {
      EXPECT_LE(refined.stats.max_edge_over_interval, 1.0);
      EXPECT_EQ(refined.stats.long_edges_left, 0u);
    }
    EXPECT_GT(refined.stats.offset_vs_exact_max_mm, 0);
    for (const auto v : refined.offset_mesh.vertices()) {
      const auto p = refined.offset_mesh.point(v);
      const engine::DropResult drop = drop_cutter.drop(p[0], p[1]);
      if (!drop.hit) continue;  // counted in unreachable_vertices
      ASSERT_NEAR(p[2] - 4, drop.tip_z_mm, 1e-9) << p;
      // The contact is on the ball's surface: r from the CL point.
      EXPECT_NEAR(engine::distance(engine::Vec3{p[0], p[1], p[2]}, refined.vertex_data[v.idx()].contact), 4, 1e-6);
    }
  }
}

TEST(DropCutterLocator, LocateAboveIsTheFullDropWhateverTheFloor) {
  // The floor is only a search hint: below the answer it prunes, above it the locator falls back to the
  // full drop. Either way the answer is the same (the remeshed vertices' re-drops guess from a chord).
  for (const char* name : {"dome", "bowl", "face"}) {
    SCOPED_TRACE(name);
    const engine::TriMesh design = engine::make_named_surface(name, 16);
    const engine::DropCutter drop_cutter(design, 4);
    const engine::DropCutterLocator locator(drop_cutter);
    int compared = 0;
    for (double x = -40; x <= 40; x += 7.3) {
      for (double y = -40; y <= 40; y += 6.1) {
        const auto full = locator.locate(x, y);
        if (!full) continue;
        for (const double offset : {-5.0, -0.05, -1e-9, 1e-9, 0.05, 5.0}) {
          const auto above = locator.locate_above(x, y, full->cl_point.z + offset);
          ASSERT_TRUE(above) << x << " " << y << " " << offset;
          EXPECT_NEAR(above->cl_point.z, full->cl_point.z, 1e-12) << x << " " << y << " " << offset;
          ++compared;
        }
      }
    }
    EXPECT_GT(compared, 300);
  }
}

TEST(DropCutterLocator, ExactModeWithCoarseningAndRemeshingLeavesEveryVertexExact) {
  // Remeshed vertices are re-dropped from their stand-in height as a guess: on the concave bowl that guess is
  // above the answer (a chord over a concave CL surface), on the dome below it.
  for (const char* name : {"dome", "bowl"}) {
    SCOPED_TRACE(name);
    const engine::TriMesh design = engine::make_named_surface(name, 60);
    const engine::DropCutter drop_cutter(design, 4);
    const auto refined = refine_exact(design, drop_cutter, true);
    EXPECT_GT(refined.stats.remesh_vertices_in, 0u);
    for (const auto v : refined.offset_mesh.vertices()) {
      const auto p = refined.offset_mesh.point(v);
      const engine::DropResult drop = drop_cutter.drop(p[0], p[1]);
      ASSERT_TRUE(drop.hit) << p;
      ASSERT_NEAR(p[2] - 4, drop.tip_z_mm, 1e-9) << p;
    }
  }
}

TEST(DropCutterLocator, RadiusMustMatchTheDropCutters) {
  const engine::TriMesh design = engine::make_named_surface("dome", 6);
  const engine::DropCutter drop_cutter(design, 3);
  engine::RefineOptions options;
  options.radius_mm = 4;
  EXPECT_THROW(engine::refine_offset_mesh(design, options, &drop_cutter), common::InputError);
  EXPECT_THROW(engine::refine_offset_mesh(design, options, static_cast<const engine::DropCutter*>(nullptr)),
               common::InputError);
}

}  // namespace
