#pragma once
// CutterLocator: where a ball of radius r rests on the design mesh at a given (x, y). The exact mode of the
// refinement needs only this, so it can be fed by the exact drop-cutter (engine::DropCutter,
// engine/geometry/drop_cutter.h, through drop_cutter_locator) or, in tests, by an analytic surface.
#include <cstdint>
#include <optional>

#include "engine/core/vec3.h"

namespace engine {

struct CutterLocation {
  Vec3 cl_point;           // ball centre (tip + r z)
  Vec3 contact;            // CC point: where the ball touches the mesh
  std::int64_t face = -1;  // design face touched (-1: not known, e.g. an analytic surface)
};

class CutterLocator {
 public:
  virtual ~CutterLocator() = default;
  /// The lowest non-gouging ball position at (x, y), or nothing when the ball touches no part of the mesh.
  /// Must be safe to call from several threads at once.
  virtual std::optional<CutterLocation> locate(double x_mm, double y_mm) const = 0;
  /// The same when the caller knows the answer's CL height is at least floor_cl_z_mm (a ball that touches a
  /// design point on its lower half cannot go lower): a locator may search less. Default: locate().
  virtual std::optional<CutterLocation> locate_above(double x_mm, double y_mm, double floor_cl_z_mm) const {
    (void)floor_cl_z_mm;
    return locate(x_mm, y_mm);
  }
};

}  // namespace engine
