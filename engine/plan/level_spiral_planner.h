#pragma once
// The spiral strategy (the default; beyond the paper's vertex spiral, which stays as `vertex-spiral`): one
// continuous spiral per chain of levels over the refined CL surface, computed from the geometry, not from
// the order of the mesh's vertices, so the path does not depend on the tessellation.
//
//   STEP 1  levels (contour_levels.h): the outline, then loops whose contact distance from the level before,
//           as cut, is the spacing (0.92 intervals); a strip narrower than a level gets a ridge loop
//   STEP 2  the forest of levels and its chains (level_tree.h)
//   STEP 3  each chain as one open path (spiral_morph.h): its first loop once round, then revolution after
//           revolution from each level to the next, then its last loop once round; the morph points are
//           re-dropped onto the exact CL surface. An outline is cut only from where the first revolution,
//           measured from its swept balls, leaves the rim over 0.81 h (at most about half of it is
//           left to the revolution, less on a steep or jagged rim). Chains in cutting order: depth first,
//           each child chain started at its point nearest the tool
//   STEP 4  coverage (contour_coverage.h): every point of the design keeps at most 0.9 h, measured from the
//           balls swept along the path; spurs where it does not (the corners of levels)
//   STEP 5  the walk: chains one after another, joined by feeding over the CL surface along the shortest
//           chain of offset edges (surface_link.h) within an area, a retract only between areas
//
// Nothing the ball can touch is refused: where the contact jumps (a hollow narrower than the ball) the CL
// surface bridges the hollow and the coverage test judges what the swept balls leave. Exact mode only.
#include "engine/plan/contour_planner.h"

namespace engine {

/// Plans `refined` (exact CL mesh with its vertex data) as spirals; `probe` re-drops the points (required).
/// `options` as the contour strategy's (level spacing, coverage). Throws InputError for options out of range,
/// an area without boundary (a closed surface), or PathWriter's own checks.
ContourToolPath plan_level_spiral(const RefinedOffset& refined, const TipProbe& probe, const ContourOptions& options,
                                  const PathSettings& settings, double scallop_mm);

}  // namespace engine
