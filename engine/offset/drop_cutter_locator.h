#pragma once
// The exact drop-cutter of the design mesh (engine::DropCutter) as a CutterLocator.
#include "engine/geometry/drop_cutter.h"
#include "engine/offset/cutter_locator.h"

namespace engine {

class DropCutterLocator : public CutterLocator {
 public:
  explicit DropCutterLocator(const DropCutter& drop_cutter) : drop_cutter_(drop_cutter) {}
  /// CL point = (x, y, tip + r) and the drop's contact; nothing when the ball touches no triangle.
  std::optional<CutterLocation> locate(double x_mm, double y_mm) const override;
  /// Through DropCutter::drop_above (falls back to drop() should nothing lie above the floor).
  std::optional<CutterLocation> locate_above(double x_mm, double y_mm, double floor_cl_z_mm) const override;

 private:
  const DropCutter& drop_cutter_;
};

}  // namespace engine
