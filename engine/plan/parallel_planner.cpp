#include "engine/plan/parallel_planner.h"

#include <cmath>
#include <optional>
#include <vector>

#include "common/error.h"

namespace engine {
namespace {

// One drive plane's drops: tip heights (nothing where the ball misses) at x_min + i * step.
struct Pass {
  double y_mm = 0;
  std::vector<std::optional<double>> tip_z_mm;
};

}  // namespace

ParallelToolPath plan_parallel(const TipProbe& probe, const ParallelOptions& o, const PathSettings& settings) {
  if (!(o.spacing_mm > 0) || !(o.sampling_mm > 0))
    throw common::InputError("parallel strategy: spacing and sampling must be > 0 mm");
  const double width = o.bounds_max_mm.x - o.bounds_min_mm.x, height = o.bounds_max_mm.y - o.bounds_min_mm.y;
  const auto samples = static_cast<std::size_t>(std::ceil(width / o.sampling_mm)) + 1;
  const auto planes = static_cast<std::size_t>(std::ceil(height / o.spacing_mm)) + 1;
  if (static_cast<double>(samples) * static_cast<double>(planes) > 5e7)
    throw common::InputError("parallel strategy: " + std::to_string(samples * planes) +
                             " drop points is too many; raise the sampling step or the spacing");
  const double step_x = samples > 1 ? width / static_cast<double>(samples - 1) : 0;
  const double step_y = planes > 1 ? height / static_cast<double>(planes - 1) : 0;
  const double r = settings.radius_mm;

  ParallelToolPath out;
  PathWriter writer(settings);
  bool cutting = false;  // the tool is down at the end of the previous run
  for (std::size_t k = 0; k < planes; ++k) {
    Pass pass;
    pass.y_mm = o.bounds_min_mm.y + static_cast<double>(k) * step_y;
    pass.tip_z_mm.resize(samples);
    bool any = false;
    for (std::size_t i = 0; i < samples; ++i) {
      pass.tip_z_mm[i] = probe.tip_z_mm(o.bounds_min_mm.x + static_cast<double>(i) * step_x, pass.y_mm);
      any |= pass.tip_z_mm[i].has_value();
    }
    if (!any) {
      cutting = false;  // an empty plane: never link across it
      continue;
    }
    ++out.passes;
    const bool reversed = (out.passes % 2) == 0;  // zig-zag
    bool first_of_pass = true;
    for (std::size_t n = 0; n < samples; ++n) {
      const std::size_t i = reversed ? samples - 1 - n : n;
      if (!pass.tip_z_mm[i]) {
        cutting = false;  // a gap: the next contact re-enters from the safe height
        continue;
      }
      const Vec3 cl{o.bounds_min_mm.x + static_cast<double>(i) * step_x, pass.y_mm, *pass.tip_z_mm[i] + r};
      ++out.cl_points;
      if (!writer.started()) {
        writer.enter_from_safe_height(cl, -1);
      } else if (!cutting) {
        writer.retract_and_reenter(cl, -1);
      } else {
        writer.feed_to_cl(cl, -1, first_of_pass);  // zig-zag link at a pass start, ordinary step otherwise
      }
      cutting = true;
      first_of_pass = false;
    }
  }
  out.path = writer.finish();  // runs the exact-mode guard, which fills the stats
  out.stats = writer.stats();
  return out;
}

}  // namespace engine
