#pragma once
// What the planner tests measure of a planned path: the cut on a Z-map and the path's length against the area.
#include "engine/plan/plan_summary.h"
#include "engine/verify/verify_run.h"

namespace plan_test {

/// The path cut into a Z-map of cells `scallop_mm` wide by a ball of `radius_mm`, judged against the design
/// with the scallop as the allowance.
inline engine::ErrorStats cut_on_a_zmap(const engine::TriMesh& design, const engine::ToolPath& path, double radius_mm,
                                        double scallop_mm) {
  engine::VerifyRequest v;
  v.radius_mm = radius_mm;
  v.allowance_mm = scallop_mm;
  v.grid_mm = scallop_mm;
  return engine::verify_moves(design, v, [&path](engine::MoveSink& sink) { path.replay(sink); }).stats;
}

/// Feed length / (area planned / flat interval): the efficiency figure of the benchmarks.
inline double feed_over_area_per_interval(const engine::PlanSummary& s) {
  return s.feed_length_mm / ((s.area_in_mm2 - s.area_left_out_mm2) / s.interval_flat_mm);
}

}  // namespace plan_test
