#pragma once
// Contour strategy (beyond the paper; `plan --strategy contour`): rows along the level curves of the distance
// from the boundary over the refined CL mesh, spaced a fixed fraction of the interval, instead of through the
// mesh's vertices. The paper's rows are as far apart as the mesh's triangles are high (about 0.6 L on an
// isotropic mesh); level rows can stand 0.9 L apart, so the path is about area / (0.9 L) long.
//
//   STEP 1  field T = distance from the boundary in intervals (boundary_distance.h)
//   STEP 2  rows: the boundary loops (the paper's first row), then the loops of T = s, 2 s, ... (level_loops.h),
//           every point re-dropped onto the design surface
//   STEP 3  coverage: every CL vertex and face centre must lie within coverage_ratio x L / 2 of a row (in CL
//           and in contact distance), the farthest a point between two cuts may be for the scallop to stay
//           within h. Where it is not (the corners of a level, where the next level is sqrt 2 s away):
//
//              level k   *-----*-----*       a spur from the nearest row point out to the uncovered point
//                                    |  .    and back, inserted in that row; farthest points first, each
//              level k+1 *-----*     |   u   spur covering its neighbours
//                              |     |
//   STEP 4  order: levels outside in, the nearest loop of a level next; each loop is entered at its point
//           nearest the tool and walked once round. The step to it is a feed when within one interval (in CL
//           and contact distance), else a retract and re-entry (PathWriter).
//
// Every step is within an interval: points along a loop lie on the edges of one face, spurs are split.
// Exact mode only (the CL points come from the drop-cutter). Known limits: the field is first order, so
// levels are a few percent closer or farther than s where the mesh is irregular; coverage catches the
// farther ones. A connected area without boundary has no field and is not cut (InputError).
#include <cstddef>

#include "engine/offset/refine_offset.h"
#include "engine/plan/path_writer.h"
#include "engine/plan/tip_probe.h"

namespace engine {

struct ContourOptions {
  double level_spacing = 0.91;   // intervals between consecutive levels
  double coverage_ratio = 0.95;  // of L / 2: the farthest a point of the surface may lie from the rows
};

struct ContourToolPath {
  ToolPath path;
  PathStats stats;
  std::size_t rows = 0;                 // loops walked (boundary loops included)
  std::size_t levels = 0;               // highest level + 1
  std::size_t spurs = 0;                // coverage spurs inserted
  std::size_t areas = 0;                // connected areas of the CL mesh
  std::size_t cl_points = 0;            // row and spur points
  double max_step_over_interval = 0;    // contact distance of a feed step / smaller interval of its ends
};

/// Plans `refined` (exact CL mesh with its vertex data) along levels; `probe` re-drops the points (required).
/// Throws InputError for options out of range, an area without boundary, a surface the ball cannot follow
/// (concave flags or contact jumps in refined.stats: coverage by contact distance does not hold there), or
/// PathWriter's own checks (a safe height that does not clear the part).
ContourToolPath plan_contour(const RefinedOffset& refined, const TipProbe& probe, const ContourOptions& options,
                             const PathSettings& settings);

}  // namespace engine
