#pragma once
// Test helper: the exact ball position over a smooth sphere (convex dome or concave bowl) in closed form,
// standing in for the drop-cutter in exact-mode tests.
#include <cmath>

#include "engine/offset/cutter_locator.h"

namespace engine_test {

class SphereLocator : public engine::CutterLocator {
 public:
  // centre_z: sphere centre on the Z axis; convex: the ball rides outside (dome), else inside (bowl).
  SphereLocator(double centre_z_mm, double sphere_radius_mm, double ball_radius_mm, bool convex)
      : centre_z_(centre_z_mm), sphere_(sphere_radius_mm), ball_(ball_radius_mm), convex_(convex) {}

  std::optional<engine::CutterLocation> locate(double x_mm, double y_mm) const override {
    const double reach = convex_ ? sphere_ + ball_ : sphere_ - ball_;
    const double rr = reach * reach - x_mm * x_mm - y_mm * y_mm;
    if (rr < 0) return std::nullopt;
    const double z = convex_ ? centre_z_ + std::sqrt(rr) : centre_z_ - std::sqrt(rr);
    const engine::Vec3 cl{x_mm, y_mm, z};
    const engine::Vec3 centre{0, 0, centre_z_};
    const engine::Vec3 contact = centre + (cl - centre) * (sphere_ / reach);
    return engine::CutterLocation{cl, contact};
  }

 private:
  double centre_z_, sphere_, ball_;
  bool convex_;
};

}  // namespace engine_test
