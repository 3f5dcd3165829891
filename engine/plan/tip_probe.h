#pragma once
// TipProbe: what the planner asks of the design surface in exact mode and for the parallel baseline: the
// lowest tool-tip height at (x, y) at which the ball touches the design mesh without cutting into it (an exact
// drop-cutter). The pipeline implements it with engine::DropCutter; tests may use analytic surfaces.
#include <optional>

#include "engine/core/vec3.h"

namespace engine {

/// A drop with the point the ball touches (when the probe knows it).
struct TipDrop {
  double tip_z_mm = 0;
  std::optional<Vec3> contact_mm;
};

class TipProbe {
 public:
  virtual ~TipProbe() = default;
  /// Tip height (mm) of the ball dropped onto the design mesh at (x, y); nothing where the ball misses it.
  /// Must be const and thread-safe.
  virtual std::optional<double> tip_z_mm(double x_mm, double y_mm) const = 0;
  /// The tip height only when it is above `floor_tip_z_mm` (nothing otherwise, or where the ball misses): the
  /// question a gouge check asks, which an indexed drop-cutter answers faster than the full drop.
  virtual std::optional<double> tip_z_above_mm(double x_mm, double y_mm, double floor_tip_z_mm) const {
    const auto z = tip_z_mm(x_mm, y_mm);
    if (z && *z > floor_tip_z_mm) return z;
    return std::nullopt;
  }
  /// The drop at (x, y) with its contact point; this default knows no contact (analytic test surfaces).
  virtual std::optional<TipDrop> drop_with_contact(double x_mm, double y_mm) const {
    const auto z = tip_z_mm(x_mm, y_mm);
    if (!z) return std::nullopt;
    return TipDrop{*z, std::nullopt};
  }
  /// The drop at (x, y) with its contact, only when its tip is above `floor_tip_z_mm` (a guess just below the
  /// answer lets an indexed drop-cutter skip most triangles); nothing otherwise.
  virtual std::optional<TipDrop> drop_with_contact_above(double x_mm, double y_mm, double floor_tip_z_mm) const {
    auto d = drop_with_contact(x_mm, y_mm);
    if (d && d->tip_z_mm > floor_tip_z_mm) return d;
    return std::nullopt;
  }
  /// Height of the design surface itself at (x, y) (not of a ball on it); nothing where unknown or off it.
  virtual std::optional<double> surface_z_mm(double, double) const { return std::nullopt; }
  /// The longest edge of the design's facets (0: a smooth surface), which bounds how far they sag.
  virtual double longest_facet_edge_mm() const { return 0; }
  /// Ball radius (mm) the heights are for.
  virtual double radius_mm() const = 0;
};

}  // namespace engine
