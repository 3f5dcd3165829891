#pragma once
// Barycentric weights of a point in the XY projection of a triangle: the one point-in-triangle computation of
// the drop-cutter's facet test, the mesh analysis' "covered from above" ray and the CL surface stand-in. Each
// caller applies its own inside tolerance to the weights.
#include <cmath>
#include <limits>
#include <optional>

#include "engine/core/vec3.h"

namespace engine {

struct XyWeights {
  double l1 = 0, l2 = 0;  // weights of b and c; a has 1 - l1 - l2
};

/// Weights of (x, y) in the XY projection of triangle abc; nothing when |det| of that projection is below
/// `min_abs_det` (the default rejects exactly zero only).
inline std::optional<XyWeights> xy_barycentric(Vec3 a, Vec3 b, Vec3 c, double x, double y,
                                               double min_abs_det = std::numeric_limits<double>::denorm_min()) {
  const double det = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
  if (std::abs(det) < min_abs_det) return std::nullopt;
  return XyWeights{((x - a.x) * (c.y - a.y) - (c.x - a.x) * (y - a.y)) / det,
                   ((b.x - a.x) * (y - a.y) - (x - a.x) * (b.y - a.y)) / det};
}

}  // namespace engine
