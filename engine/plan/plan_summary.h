#pragma once
// PlanSummary: what `spiraldnc plan` reports about a tool path (the JSON report, --report plan.json), and the
// measurements behind it that need the planner's own data (step over interval, peak memory).
#include <string>
#include <vector>

#include "engine/offset/refine_offset.h"
#include "engine/offset/refine_stats.h"  // peak_memory_mb()
#include "engine/plan/cl_graph.h"
#include "engine/plan/spiral_planner.h"
#include "engine/toolpath/tool_path.h"

namespace engine {

/// A feed joint turning more than this is a sharp turn (the report's sharp_turns).
inline constexpr double kSharpTurnDegrees = 45;

struct PlanSummary {
  std::string strategy;   // "spiral" | "vertex-spiral" | "parallel" | "contour"
  std::string mode;       // "exact" | "paper"
  std::string curvature;  // the interval's curvature: "principal" | "mean" (spiral)
  double radius_mm = 0, scallop_mm = 0;
  std::size_t triangles_in = 0;     // design mesh faces as loaded
  std::size_t offset_vertices = 0;  // spiral: refined offset mesh vertices
  std::size_t cl_points = 0;        // cutter locations used (mesh vertices or drop samples)
  std::size_t inserted_points = 0;  // exact mode: drop points added inside segments
  double feed_length_mm = 0, rapid_length_mm = 0;
  std::size_t rows = 0, retracts = 0, corner_escapes = 0, areas = 0, resume_points = 0;
  std::size_t surface_links = 0;       // spiral with surface links: corner escapes fed over the cut surface
  double surface_link_mm = 0;          // their feed length (part of feed_length_mm)
  std::size_t levels = 0;              // spiral, contour: levels from the boundary (the boundary is level 0)
  std::size_t chains = 0;              // spiral: continuous spirals (one per chain of levels)
  std::size_t coverage_spurs = 0;      // spiral, contour: spurs into the gaps at the levels' corners
  std::size_t coverage_left = 0;       // spiral, contour: samples of the design left over the allowance
  std::size_t sharp_turns = 0;         // feed joints turning more than kSharpTurnDegrees
  double max_step_over_interval = 0;   // spiral, contour: contact distance of a step / smaller interval of its ends
  std::size_t contact_jump_steps = 0;  // steps left out of that maximum: CL step below the floor of
                                       // triangle_list.h (the ball bridges a concave corner; flagged there)
  double max_gouge_found_mm = 0;       // exact mode: deepest chord dip past half the tolerance (removed)
  double machining_time_s = 0;         // programmed feeds + rapids at the machine's rate
  double estimated_time_s = 0;         // the program as the machine runs it: accelerations, look-ahead, group 10
  double area_in_mm2 = 0, area_left_out_mm2 = 0;      // design area, and the part not visible from +Z
  double interval_flat_mm = 0;                        // Eq. 3 at this radius and scallop (the parallel spacing default)
  std::size_t program_bytes = 0, program_blocks = 0;  // as posted (after merging)
  double seconds = 0;                                 // wall time, load to program
  double peak_memory_mb = 0;                          // process peak resident set (VmHWM)
  std::vector<std::pair<std::string, double>> stage_seconds;
  std::string refine_json;  // spiral: refine_stats_json() of the offset stage, embedded as "refine"  // load, visible,
                            // refine, plan, write ...
};

/// The summary as a JSON object (keys as the fields above), pretty-printed.
std::string plan_summary_json(const PlanSummary& summary);

/// Largest (distance between the contact points of a step's two ends) / min(interval of the two ends) over the
/// consecutive CL vertices of feed moves in `path`; `vertex_data` as refine_offset_mesh returns it. Steps whose
/// CL length is below kMinClEdgeOverInterval of the interval (contact jumps) are counted in *jumps instead,
/// as the refine stage counts its edges.
double max_step_over_interval(const ToolPath& path, const std::vector<OffsetVertexData>& vertex_data,
                              std::size_t* jumps);

}  // namespace engine
