#pragma once
// Parallel baseline (the paper's comparison, drive-plane / zig-zag): vertical drive planes at a constant
// spacing, the ball dropped onto the design mesh at a sampling step along each plane, passes linked zig-zag.
//
//   y_max  <-----------------------o   pass k+1 (reversed)
//                                  |   link: one feed move at the end of the plane when both ends touch the
//   y_k    o----------------------->        part (gouge-guarded in exact mode), else retract / re-enter
//          ^ sampling_mm   spacing_mm = distance between planes (Eq. 3 flat interval by default)
//
// Where the ball misses the mesh (holes, gaps between areas) a pass is split: retract, rapid, re-enter.
#include "engine/plan/path_writer.h"
#include "engine/plan/tip_probe.h"

namespace engine {

struct ParallelOptions {
  double spacing_mm = 1;     // between drive planes (> 0)
  double sampling_mm = 0.1;  // drop-cutter step along a plane (> 0)
  Vec3 bounds_min_mm;        // region the ball centre covers (the pipeline: the design mesh's XY bounds
                             // grown by the overrun)
  Vec3 bounds_max_mm;
};

struct ParallelToolPath {
  ToolPath path;
  PathStats stats;
  std::size_t passes = 0;     // drive planes with at least one contact
  std::size_t cl_points = 0;  // sampled positions that touch the part
};

/// Plans the zig-zag over `probe` (passes along X, planes at constant Y). Throws InputError for a spacing or
/// sampling <= 0, or for more than 50 million samples (a typo in the step, not a job).
ParallelToolPath plan_parallel(const TipProbe& probe, const ParallelOptions& options, const PathSettings& settings);

}  // namespace engine
