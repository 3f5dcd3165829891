#include "engine/plan/gouge_guard.h"

#include <algorithm>
#include <cmath>

namespace engine {
namespace {

struct Deepest {
  double depth_mm = 0;
  Vec3 drop_tip;  // probe point at the deepest sample
};

// Deepest sample deeper than `floor_depth_mm` (depth 0 when none is): each drop only asks whether the part
// rises above the segment by more than the deepest depth found so far.
Deepest deepest_sample(const TipProbe& probe, const Vec3& a, const Vec3& b, const GougeGuardOptions& o,
                       double floor_depth_mm) {
  const double xy = std::hypot(b.x - a.x, b.y - a.y);
  Deepest d;
  if (xy < 1e-9) return d;  // vertical: below-ness at an end is the end's own business
  const double spacing = sample_spacing_mm(o, probe.radius_mm());
  const int n = std::max(o.samples_per_segment, static_cast<int>(std::ceil(xy / spacing)) - 1);
  double floor = floor_depth_mm;
  for (int k = 1; k <= n; ++k) {
    const double t = static_cast<double>(k) / (n + 1);
    const Vec3 p = a + (b - a) * t;
    const auto z = probe.tip_z_above_mm(p.x, p.y, p.z + floor);
    if (z && *z - p.z > floor) {
      d = {*z - p.z, {p.x, p.y, *z}};
      floor = d.depth_mm;
    }
  }
  return d;
}

double refine(const TipProbe& probe, const Vec3& a, const Vec3& b, const GougeGuardOptions& o, int depth,
              std::vector<Vec3>& inserted) {
  // Only a dip past the refinement threshold is refined, so the drops need only look above it: most samples
  // of a convex chord sag a little below the surface, and proving that nothing rises past the threshold
  // spares the drop-cutter the search for the exact height. The deepest sample past it is the same either way.
  const Deepest d = deepest_sample(probe, a, b, o, o.refine_fraction * o.tolerance_mm);
  const double xy = std::hypot(b.x - a.x, b.y - a.y);
  if (d.depth_mm <= o.refine_fraction * o.tolerance_mm || depth >= o.max_depth || xy < o.min_segment_mm)
    return d.depth_mm;
  refine(probe, a, d.drop_tip, o, depth + 1, inserted);
  inserted.push_back(d.drop_tip);
  refine(probe, d.drop_tip, b, o, depth + 1, inserted);
  return d.depth_mm;
}

}  // namespace

double sample_spacing_mm(const GougeGuardOptions& o, double radius_mm) {
  if (o.max_sample_spacing_mm > 0) return o.max_sample_spacing_mm;
  return std::max(1e-3, std::sqrt(8 * radius_mm * (1 - o.refine_fraction) * o.tolerance_mm));
}

double segment_gouge_mm(const TipProbe& probe, const Vec3& a_tip, const Vec3& b_tip, const GougeGuardOptions& options) {
  return deepest_sample(probe, a_tip, b_tip, options, 0).depth_mm;
}

bool segment_dips_below(const TipProbe& probe, const Vec3& a, const Vec3& b, const GougeGuardOptions& o,
                        double depth_mm) {
  const double xy = std::hypot(b.x - a.x, b.y - a.y);
  if (xy < 1e-9) return false;
  const int n =
      std::max(o.samples_per_segment, static_cast<int>(std::ceil(xy / sample_spacing_mm(o, probe.radius_mm()))) - 1);
  for (int k = 1; k <= n; ++k) {
    const Vec3 p = a + (b - a) * (static_cast<double>(k) / (n + 1));
    if (probe.tip_z_above_mm(p.x, p.y, p.z + depth_mm)) return true;
  }
  return false;
}

double refine_segment(const TipProbe& probe, const Vec3& a_tip, const Vec3& b_tip, const GougeGuardOptions& options,
                      std::vector<Vec3>& inserted) {
  return refine(probe, a_tip, b_tip, options, 0, inserted);
}

}  // namespace engine
