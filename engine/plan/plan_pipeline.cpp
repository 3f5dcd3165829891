#include "engine/plan/plan_pipeline.h"

#include <chrono>

#include <spdlog/fmt/fmt.h>

#include "common/error.h"
#include "engine/geometry/drop_cutter.h"
#include "engine/plan/contour_planner.h"
#include "engine/plan/level_spiral_planner.h"
#include "engine/plan/drop_cutter_probe.h"
#include "engine/plan/parallel_planner.h"
#include "engine/plan/spiral_path.h"
#include "engine/plan/visible_region.h"

namespace engine {
namespace {

class StageClock {
 public:
  explicit StageClock(PlanSummary& s) : s_(s), t_(std::chrono::steady_clock::now()) {}
  void lap(const char* name) {
    const auto now = std::chrono::steady_clock::now();
    s_.stage_seconds.emplace_back(name, std::chrono::duration<double>(now - t_).count());
    t_ = now;
  }

 private:
  PlanSummary& s_;
  std::chrono::steady_clock::time_point t_;
};

void add_totals(PlanSummary& s, const ToolPath& path, const PathStats& stats, double rapid_mm_per_min) {
  const ToolPathTotals t = path.totals(rapid_mm_per_min);
  s.feed_length_mm = t.feed_length_mm;
  s.rapid_length_mm = t.rapid_length_mm;
  s.machining_time_s = t.machining_time_s;
  s.resume_points = t.resume_points;
  s.retracts = stats.retracts;
  s.surface_links = stats.surface_links;
  s.surface_link_mm = stats.surface_link_mm;
  s.inserted_points = stats.inserted_points;
  s.max_gouge_found_mm = stats.max_gouge_found_mm;
}

}  // namespace

PlanStrategy parse_plan_strategy(const std::string& name) {
  for (const PlanStrategy s :
       {PlanStrategy::spiral, PlanStrategy::vertex_spiral, PlanStrategy::parallel, PlanStrategy::contour})
    if (name == plan_strategy_name(s)) return s;
  throw common::InputError("--strategy '" + name + "': expected spiral, vertex-spiral, parallel or contour");
}

const char* plan_strategy_name(PlanStrategy strategy) {
  switch (strategy) {
    case PlanStrategy::spiral:
      return "spiral";
    case PlanStrategy::vertex_spiral:
      return "vertex-spiral";
    case PlanStrategy::parallel:
      return "parallel";
    case PlanStrategy::contour:
      return "contour";
  }
  return "spiral";
}

PlanResult run_plan_pipeline(const TriMesh& design_mesh, const PlanRequest& request) {
  validate_interval_inputs(request.radius_mm, request.scallop_mm);
  PlanResult result;
  PlanSummary& s = result.summary;
  s.strategy = plan_strategy_name(request.strategy);
  if (plans_along_levels(request.strategy) && request.mode != RefineMode::exact)
    throw common::InputError(
        fmt::format("--strategy {} needs --mode exact (its rows are re-dropped onto the part); "
                    "the paper's positions are --strategy vertex-spiral --mode paper",
                    s.strategy));
  s.mode = request.mode == RefineMode::exact ? "exact" : "paper";
  s.radius_mm = request.radius_mm;
  s.scallop_mm = request.scallop_mm;
  s.triangles_in = design_mesh.n_faces();
  s.interval_flat_mm = path_interval_mm(request.radius_mm, request.scallop_mm, INFINITY, IntervalModel::flat_eq3);
  StageClock clock(s);

  const VisibleRegion visible = extract_visible_from_top(design_mesh);
  s.area_in_mm2 = visible.area_in_mm2;
  s.area_left_out_mm2 = visible.area_left_out_mm2;
  const TriMesh& region = visible.mesh_of(design_mesh);
  if (region.n_faces() == 0) throw common::InputError("no part of the mesh is visible from +Z");
  result.drop_cutter = std::make_shared<const DropCutter>(region, request.radius_mm);
  const DropCutter& drop_cutter = *result.drop_cutter;
  const DropCutterProbe probe(drop_cutter);
  clock.lap("visible_and_index");

  PathSettings settings = request.path;
  settings.radius_mm = request.radius_mm;
  settings.exact = request.mode == RefineMode::exact;
  settings.probe = &probe;
  if (request.strategy == PlanStrategy::parallel) {
    ParallelOptions o;
    o.spacing_mm = request.parallel_spacing_mm > 0 ? request.parallel_spacing_mm : s.interval_flat_mm;
    o.sampling_mm = request.parallel_sampling_mm > 0 ? request.parallel_sampling_mm : o.spacing_mm / 4;
    // The ball centre passes the outline by the overrun, so a contact can reach the part's edge (a rim whose
    // normal leans outwards is touched from beyond the outline, as the spiral's offset boundary row does).
    // Default 0.9 r: at r itself the ball only grazes the outline and its tip height falls vertically there,
    // steeper than any gouge check can sample.
    const double max_overrun = kDefaultOverrunOfRadius * request.radius_mm;
    const double overrun = request.parallel_overrun_mm.value_or(max_overrun);
    if (!(overrun >= 0 && overrun <= max_overrun))
      throw common::InputError(
          fmt::format("--overrun {:g} mm: must lie between 0 and {:g} mm (0.9 x the radius: "
                      "nearer r the ball only grazes the outline, too steeply for the gouge "
                      "check)",
                      overrun, max_overrun));
    o.bounds_min_mm = drop_cutter.bounds_min_mm() - Vec3{overrun, overrun, 0};
    o.bounds_max_mm = drop_cutter.bounds_max_mm() + Vec3{overrun, overrun, 0};
    ParallelToolPath planned = plan_parallel(probe, o, settings);
    clock.lap("plan");
    s.cl_points = planned.cl_points;
    s.rows = planned.passes;
    s.areas = 1;
    s.max_step_over_interval = o.spacing_mm / s.interval_flat_mm;
    add_totals(s, planned.path, planned.stats, request.rapid_mm_per_min);
    result.path = std::move(planned.path);
    s.sharp_turns = count_sharp_turns(result.path, kSharpTurnDegrees);
    return result;
  }

  RefineOptions refine;
  refine.radius_mm = request.radius_mm;
  refine.scallop_mm = request.scallop_mm;
  refine.model = request.model;
  refine.curvature = request.curvature;
  s.curvature = curvature_measure_name(request.curvature);
  refine.mode = request.mode;
  refine.vertex_limit = request.vertex_limit;
  refine.coarsen = request.coarsen;
  refine.ring_align = request.ring_align;
  result.refined = refine_offset_mesh(region, refine, &drop_cutter);
  s.offset_vertices = result.refined->offset_mesh.n_vertices();
  s.refine_json = refine_stats_json(result.refined->stats);
  clock.lap("refine");
  if (request.stop_after_subdivide) return result;
  if (plans_along_levels(request.strategy)) {
    ContourToolPath planned =
        request.strategy == PlanStrategy::spiral
            ? plan_level_spiral(*result.refined, probe, request.contour, settings, request.scallop_mm)
            : plan_contour(*result.refined, probe, request.contour, settings, request.scallop_mm);
    clock.lap("moves");
    s.chains = planned.chains;
    s.cl_points = planned.cl_points;
    s.rows = planned.rows;
    s.levels = planned.levels;
    s.coverage_spurs = planned.spurs;
    s.coverage_left = planned.coverage_left;
    s.areas = planned.areas;
    s.max_step_over_interval = planned.max_step_over_interval;
    add_totals(s, planned.path, planned.stats, request.rapid_mm_per_min);
    result.path = std::move(planned.path);
    s.sharp_turns = count_sharp_turns(result.path, kSharpTurnDegrees);
    return result;
  }

  const CLGraph graph(result.refined->offset_mesh);
  const SpiralPlan rows = plan_spiral_rows(graph);
  clock.lap("spiral_rows");
  SpiralToolPath planned = spiral_tool_path(graph, rows, settings);
  clock.lap("moves");
  s.cl_points = graph.vertex_count();
  s.rows = rows.rows.size();
  s.corner_escapes = rows.corner_escapes;
  s.areas = rows.areas;
  s.max_step_over_interval = max_step_over_interval(planned.path, result.refined->vertex_data, &s.contact_jump_steps);
  add_totals(s, planned.path, planned.stats, request.rapid_mm_per_min);
  result.path = std::move(planned.path);
  s.sharp_turns = count_sharp_turns(result.path, kSharpTurnDegrees);
  return result;
}

}  // namespace engine
