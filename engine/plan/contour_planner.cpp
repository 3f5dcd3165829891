#include "engine/plan/contour_planner.h"

#include <spdlog/fmt/fmt.h>

#include <algorithm>

#include "common/error.h"
#include "engine/plan/contour_coverage.h"
#include "engine/plan/contour_levels.h"
#include "engine/plan/contour_walk.h"

namespace engine {

void check_contour_options(const ContourOptions& options, double scallop_mm) {
  if (!(options.level_spacing > 0 && options.level_spacing <= 1))
    throw common::InputError(
        fmt::format("contour level spacing {:g}: must lie in (0, 1] intervals", options.level_spacing));
  if (!(options.coverage_ratio > 0 && options.coverage_ratio <= 1))
    throw common::InputError(fmt::format("contour coverage ratio {:g}: must lie in (0, 1]", options.coverage_ratio));
  if (!(options.residue_share > 0 && options.residue_share <= 1))
    throw common::InputError(fmt::format("contour residue share {:g}: must lie in (0, 1]", options.residue_share));
  if (!(scallop_mm > 0)) throw common::InputError(fmt::format("contour scallop {:g} mm: must be > 0", scallop_mm));
}

ContourToolPath plan_contour(const RefinedOffset& refined, const TipProbe& probe, const ContourOptions& options,
                             const PathSettings& settings, double scallop_mm) {
  check_contour_options(options, scallop_mm);
  // The levels are spaced by contact distance, which stops measuring the cut where the contact jumps: a
  // hollow narrower than the ball, or edges the refinement left whole for that reason.
  if (refined.stats.concave_flags > 0 || refined.stats.contact_jump_edges > 0)
    throw common::InputError(fmt::format(
        "--strategy contour: the ball cannot follow the surface ({} design vertices in a hollow narrower than the "
        "ball, {} edges where its contact jumps), so its coverage test does not hold there: use --strategy spiral",
        refined.stats.concave_flags, refined.stats.contact_jump_edges));
  ContourToolPath out;
  double max_interval = 0;
  for (const OffsetVertexData& d : refined.vertex_data) max_interval = std::max(max_interval, d.interval_mm);
  const double limit = options.coverage_ratio * 0.5;
  std::vector<ContourRow> rows = level_rows(refined, options.level_spacing, limit, probe, max_interval, &out.areas);
  for (ContourRow& r : rows) {
    out.levels = std::max<std::size_t>(out.levels, r.level + 1);
    split_bent_steps(r, settings.radius_mm, settings.gouge.tolerance_mm, probe);
  }
  CutStepBins bins = row_step_bins(rows, max_interval);
  const CoverageLimits limits{options.residue_share * scallop_mm, settings.radius_mm, limit,
                              settings.gouge.tolerance_mm};
  const auto open = uncovered_points(refined, bins, limits, probe);
  out.coverage_left = add_coverage_spurs(rows, bins, open, limits, probe);
  walk_contour_rows(rows, settings, out);
  return out;
}

}  // namespace engine
