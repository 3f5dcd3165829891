#pragma once
// The one place the planning chain is spelled out:
//   design mesh -> visible from +Z -> drop-cutter -> offset + local subdivision -> [spiral] levels -> spirals
//                                                                               -> [contour] levels -> loops
//                                                                               -> [vertex-spiral] vertex rows
//                                                 -> [parallel] drive planes, drop-cutter samples -> moves
#include <memory>
#include <optional>

#include "engine/offset/refine_offset.h"
#include "engine/plan/contour_planner.h"
#include "engine/plan/path_writer.h"
#include "engine/plan/plan_summary.h"

namespace engine {

class DropCutter;

enum class PlanStrategy { spiral, vertex_spiral, parallel, contour };

/// Parses "spiral" | "vertex-spiral" | "parallel" | "contour"; InputError naming the value otherwise.
PlanStrategy parse_plan_strategy(const std::string& name);

/// The name parse_plan_strategy reads for `strategy`.
const char* plan_strategy_name(PlanStrategy strategy);

/// The strategies that plan along levels of the CL surface (their rows are re-dropped: exact mode only).
inline bool plans_along_levels(PlanStrategy s) { return s == PlanStrategy::spiral || s == PlanStrategy::contour; }

/// The parallel strategy's default overrun of the outline, as a fraction of the ball radius.
inline constexpr double kDefaultOverrunOfRadius = 0.9;

struct PlanRequest {
  double radius_mm = 4;
  double scallop_mm = 0.01;
  PlanStrategy strategy = PlanStrategy::spiral;
  RefineMode mode = RefineMode::exact;  // exact: CL points exact and every segment gouge-guarded
  IntervalModel model = IntervalModel::exact_eq2;
  CurvatureMeasure curvature = CurvatureMeasure::principal;  // the radius the spiral's interval is judged by
  std::size_t vertex_limit = 5000000;
  bool coarsen = true;
  bool ring_align = false;                    // vertex spiral: rows along rings from the boundary (ring_align.h)
  PathSettings path;                          // feeds, safe Z, resume interval, gouge tolerance
  double rapid_mm_per_min = 10000;            // for the machining time estimate
  double parallel_spacing_mm = 0;             // 0: Eq. 3 flat interval
  double parallel_sampling_mm = 0;            // 0: a quarter of the spacing
  std::optional<double> parallel_overrun_mm;  // ball centre beyond the outline, 0 to kDefaultOverrunOfRadius r
                                              // (InputError otherwise); none: kDefaultOverrunOfRadius r
  ContourOptions contour;                     // spiral and contour strategies: level spacing and coverage
  bool stop_after_subdivide = false;          // refined offset mesh only, no tool path
};

struct PlanResult {
  ToolPath path;                                  // empty when stopped after subdivision
  PlanSummary summary;                            // triangles_in, seconds and memory filled by the caller too
  std::optional<RefinedOffset> refined;           // all but parallel: the refined offset mesh planned on
  std::shared_ptr<const DropCutter> drop_cutter;  // over the visible design region, for the post's gouge guard
};

/// Runs the chain on `design_mesh` (faces oriented towards +Z). InputError for bad radius/scallop, a vertex
/// limit exceeded, a safe height that does not clear the part, or nothing visible from +Z.
PlanResult run_plan_pipeline(const TriMesh& design_mesh, const PlanRequest& request);

}  // namespace engine
