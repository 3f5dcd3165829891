#pragma once
// Contour strategy (beyond the paper; `plan --strategy contour`): rows along levels offset from the outline
// over the refined CL mesh, a fixed fraction of the interval apart, instead of through the mesh's vertices.
// The paper's rows are as far apart as the mesh's triangles are high (about 0.6 L on an isotropic mesh);
// levels stand 0.92 L apart, so the path is about area / (0.92 L) long.
//
//   STEP 1  level 0 = the boundary loops (the paper's first row)
//   STEP 2  level k + 1 = where the contact distance from level k (in intervals, signed: + on its inner side,
//           measured at the vertices within a band around it) reaches the spacing, by marching triangles
//           (level_loops.h); every point re-dropped onto the design (exact CL point and contact), and moved
//           back onto the spacing where the interpolated field put it farther (across the field's creases, as
//           at a corner's diagonal). Each level is measured from the one before as cut, so the spacing does not
//           drift across the part. A strip narrower than a level left where two fronts meet gets one ridge
//           loop, and a last level that would be a sliver round a ridge one loop off it (contour_levels.h).
//   STEP 3  coverage (contour_coverage.h): every point of the design (faces sampled, finely where near the
//           allowance) may keep at most residue_share x h of material, measured exactly from the balls swept
//           along the steps, not by a scallop model. Where a level turns a corner the next is sqrt 2
//           spacings away:
//              level k    *-----*-----*            a spur out towards the uncovered point u and back, from
//                                     |  u         the row point whose spur covers most of the gap (here the
//              level k+1  *-----*     |            inner level's corner, along the diagonal), ending short
//                               |  .  |            of u by 0.7 x coverage_ratio x L / 2; most material first
//                               *-----*
//
//   STEP 4  order (contour_walk.h): of the loops one feed step away (within an interval in CL and contact
//           distance), after cutting on along the last loop for up to 4 intervals or the plunge a retract would
//           need, the lowest level; when none is, the nearest loop of the lowest level left, by a retract.
//
// Every step is within an interval: points along a loop lie on the edges of one face; spurs are split. Steps
// whose chord would sag below the CL surface by more than the gouge tolerance are split first (contour_rows.h),
// so that coverage is judged on the path as the gouge guard leaves it.
// Exact mode only (every point comes from the drop-cutter). Moves carry the offset vertex nearest each point
// as cl_index (resume bookkeeping), not a vertex the point lies at. Known limits: the coverage is judged at
// samples about 0.05 mm apart and on the steps as straight segments (the gouge guard lifts convex chords a few
// um), hence the 10 % margin of residue_share; a surface the ball cannot follow (concave flags, contact jumps)
// is refused, as the levels' contact distance does not measure the cut there.
#include <cstddef>

#include "engine/offset/refine_offset.h"
#include "engine/plan/path_writer.h"
#include "engine/plan/tip_probe.h"

namespace engine {

struct ContourOptions {
  double level_spacing = 0.92;   // intervals between consecutive levels
  double coverage_ratio = 0.95;  // of L / 2: where ridge loops and spur ends are placed (contact distance)
  double residue_share = 0.9;    // of the scallop: the most material the coverage test lets a point keep
};

struct ContourToolPath {
  ToolPath path;
  PathStats stats;
  std::size_t rows = 0;               // loops walked (boundary loops included)
  std::size_t levels = 0;             // highest level + 1
  std::size_t spurs = 0;              // coverage spurs inserted
  std::size_t coverage_left = 0;      // samples the spurs could not bring within the allowance (expected 0)
  std::size_t areas = 0;              // connected areas of the CL mesh
  std::size_t cl_points = 0;          // row and spur points
  std::size_t chains = 0;             // spiral: continuous spirals (a chain of levels each)
  double max_step_over_interval = 0;  // contact distance of a feed step / smaller interval of its ends
};

/// InputError for a level spacing, coverage ratio or residue share outside (0, 1], or a scallop <= 0.
void check_contour_options(const ContourOptions& options, double scallop_mm);

/// Plans `refined` (exact CL mesh with its vertex data) along levels; `probe` re-drops the points (required).
/// Throws InputError for options out of range, an area without boundary, a surface the ball cannot follow
/// (concave flags or contact jumps in refined.stats: coverage by contact distance does not hold there), or
/// PathWriter's own checks (a safe height that does not clear the part).
ContourToolPath plan_contour(const RefinedOffset& refined, const TipProbe& probe, const ContourOptions& options,
                             const PathSettings& settings, double scallop_mm);

}  // namespace engine
