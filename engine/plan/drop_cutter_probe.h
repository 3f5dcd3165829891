#pragma once
// DropCutterProbe: the TipProbe of the real pipeline, the exact ball drop-cutter over the design mesh.
#include "engine/geometry/drop_cutter.h"
#include "engine/plan/tip_probe.h"

namespace engine {

class DropCutterProbe : public TipProbe {
 public:
  /// Keeps a reference to `drop_cutter`, which must outlive the probe.
  explicit DropCutterProbe(const DropCutter& drop_cutter) : drop_cutter_(drop_cutter) {}
  std::optional<double> tip_z_mm(double x_mm, double y_mm) const override {
    const DropResult d = drop_cutter_.drop(x_mm, y_mm);
    if (!d.hit) return std::nullopt;
    return d.tip_z_mm;
  }
  std::optional<double> tip_z_above_mm(double x_mm, double y_mm, double floor_tip_z_mm) const override {
    const DropResult d = drop_cutter_.drop_above(x_mm, y_mm, floor_tip_z_mm);
    if (!d.hit || !(d.tip_z_mm > floor_tip_z_mm)) return std::nullopt;
    return d.tip_z_mm;
  }
  std::optional<TipDrop> drop_with_contact(double x_mm, double y_mm) const override {
    const DropResult d = drop_cutter_.drop(x_mm, y_mm);
    if (!d.hit) return std::nullopt;
    return TipDrop{d.tip_z_mm, d.contact.position_mm};
  }
  std::optional<TipDrop> drop_with_contact_above(double x_mm, double y_mm, double floor_tip_z_mm) const override {
    const DropResult d = drop_cutter_.drop_above(x_mm, y_mm, floor_tip_z_mm);
    if (!d.hit || !(d.tip_z_mm > floor_tip_z_mm)) return std::nullopt;
    return TipDrop{d.tip_z_mm, d.contact.position_mm};
  }
  std::optional<double> surface_z_mm(double x_mm, double y_mm) const override {
    return drop_cutter_.surface_z_mm(x_mm, y_mm);
  }
  double longest_facet_edge_mm() const override { return drop_cutter_.longest_edge_mm(); }
  double radius_mm() const override { return drop_cutter_.radius_mm(); }

 private:
  const DropCutter& drop_cutter_;
};

}  // namespace engine
