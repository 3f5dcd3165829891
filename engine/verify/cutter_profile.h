#pragma once
// CutterProfile: the shape of a milling cutter's lower surface, the one thing the Z-map needs to know about a
// cutter (after OpenCAMLib's MillingCutter::height(r)). A new cutter type is one subclass.
//
//        |<- radius ->|           height_mm(d): how far above the tool TIP the lower surface is at radial
//   -----+------------+---        distance d from the axis (0 <= d <= radius_mm()).
//    \   |   tip      /  |        ball:      r - sqrt(r^2 - d^2)
//     \__|___________/   v h(d)   flat:      0
//        0     d                  bull-nose: 0 for d <= r - rc, then rc - sqrt(rc^2 - (d - r + rc)^2)
//
// Every profile here is convex and non-decreasing in d, which the sweep envelope relies on (the height along a
// straight move is then a convex function of the move parameter; see sweep_envelope.h).
#include <memory>
#include <string>

namespace engine {

class CutterProfile {
 public:
  virtual ~CutterProfile() = default;
  /// Outer radius of the cutter in mm (> 0).
  virtual double radius_mm() const = 0;
  /// Height of the lower surface above the tip at radial distance `d_mm` in [0, radius_mm()]; convex, rising.
  virtual double height_mm(double d_mm) const = 0;
  /// Ball radius when the profile is a ball (the Z-map then uses its closed-form sweep), else 0.
  virtual double ball_radius_mm() const { return 0; }
  /// Short human name, e.g. "ball r4".
  virtual std::string name() const = 0;
};

class BallCutter final : public CutterProfile {
 public:
  /// A ball-end cutter of `radius_mm` > 0 (throws common::InputError otherwise).
  explicit BallCutter(double radius_mm);
  double radius_mm() const override { return radius_mm_; }
  double height_mm(double d_mm) const override;
  double ball_radius_mm() const override { return radius_mm_; }
  std::string name() const override;

 private:
  double radius_mm_;
};

class FlatCutter final : public CutterProfile {
 public:
  /// A flat-end cutter of `radius_mm` > 0 (throws common::InputError otherwise).
  explicit FlatCutter(double radius_mm);
  double radius_mm() const override { return radius_mm_; }
  double height_mm(double d_mm) const override;
  std::string name() const override;

 private:
  double radius_mm_;
};

class BullNoseCutter final : public CutterProfile {
 public:
  /// A bull-nose (torus) cutter: outer `radius_mm`, corner radius 0 < `corner_radius_mm` <= radius_mm.
  BullNoseCutter(double radius_mm, double corner_radius_mm);
  double radius_mm() const override { return radius_mm_; }
  double height_mm(double d_mm) const override;
  std::string name() const override;

 private:
  double radius_mm_;
  double corner_radius_mm_;
};

/// "ball", "flat" or "bull" (needs corner_radius_mm) by name; throws common::InputError naming a bad value.
std::unique_ptr<CutterProfile> make_cutter(const std::string& kind, double radius_mm, double corner_radius_mm = 0);

}  // namespace engine
