#include "engine/offset/drop_cutter_locator.h"

#include <cmath>
#include <sstream>

#include "common/error.h"
#include "engine/offset/refine_offset.h"

namespace engine {

std::optional<CutterLocation> DropCutterLocator::locate(double x_mm, double y_mm) const {
  const DropResult result = drop_cutter_.drop(x_mm, y_mm);
  if (!result.hit) return std::nullopt;
  return CutterLocation{Vec3{x_mm, y_mm, result.tip_z_mm + drop_cutter_.radius_mm()}, result.contact.position_mm,
                        result.contact.face};
}

std::optional<CutterLocation> DropCutterLocator::locate_above(double x_mm, double y_mm, double floor_cl_z_mm) const {
  const double r = drop_cutter_.radius_mm();
  const DropResult result = drop_cutter_.drop_above(x_mm, y_mm, floor_cl_z_mm - r);
  if (!result.hit) return locate(x_mm, y_mm);
  return CutterLocation{Vec3{x_mm, y_mm, result.tip_z_mm + r}, result.contact.position_mm, result.contact.face};
}

RefinedOffset refine_offset_mesh(const TriMesh& design_mesh, const RefineOptions& options,
                                 const DropCutter* drop_cutter) {
  if (drop_cutter == nullptr)
    return refine_offset_mesh(design_mesh, options, static_cast<const CutterLocator*>(nullptr));
  if (std::abs(drop_cutter->radius_mm() - options.radius_mm) > 1e-9) {
    std::ostringstream message;
    message << "the drop-cutter was built for a ball of radius " << drop_cutter->radius_mm() << " mm, the refinement "
            << "asks for " << options.radius_mm << " mm";
    throw common::InputError(message.str());
  }
  const DropCutterLocator locator(*drop_cutter);
  return refine_offset_mesh(design_mesh, options, &locator);
}

}  // namespace engine
