#pragma once
// The exact lower envelope of a cutter swept along one move, evaluated at one point (qx, qy) of the Z-map:
// the lowest z the cutter's lower surface reaches above that point during the move (the surface it leaves).
//
//  Straight move, any convex profile (tip p(t) = p0 + t (p1 - p0), t in [0, 1]):
//
//      z_env(q) = min over t of  z_tip(t) + h(d(t)),   d(t) = |q - p_xy(t)|  (only where d(t) <= radius)
//
//      d(t) is convex in t, h is convex and rising, z_tip is linear -> the bracket is convex: the reachable
//      t interval [ta, tb] comes from a quadratic (d(t)^2 = radius^2) and the minimum is found to 1e-13 in t.
//
//  Straight move, ball of radius R (closed form): the swept ball is a capsule around the centre segment
//  C0 -> C1 (centres = tips + R z). A vertical line through q meets it lowest in one of three parts:
//
//            C0 ________________________ C1        ball at C0:  C0z - sqrt(R^2 - |q - C0|^2)
//           /  \        cylinder        /  \       ball at C1:  C1z - sqrt(R^2 - |q - C1|^2)
//          |    |  around the axis C0C1 |    |     cylinder:    with D = C1 - C0, s = (q - C0).D_xy / |D_xy|^2,
//           \__/________________________\__/                    rho = signed xy distance of q from the axis,
//              ^ lowest points: one per part                    k = sqrt(R^2 - rho^2):
//                                                               z = C0z + s Dz - (|D| / |D_xy|) k,
//                                                               valid when t = s - Dz k / (|D| |D_xy|) in [0,1]
//      (a lowest point of the finite cylinder on its end plane lies inside that end's ball, so the minimum of
//      the three candidates is the capsule's lowest point exactly).
//
//  Arc in XY about (cx, cy) (G2/G3), planar: the xy distance to the arc is |s - rho| when q's angle lies in the
//  swept range, else the distance to the nearer end; z_env = z + h(that distance): exact for any profile.
//  Helical arcs (z changing with the angle): minimised numerically, samples every 0.02 mm of arc refined by
//  golden section (exact up to that sampling when the minimum is not isolated between two samples).
#include <limits>

#include "engine/toolpath/move.h"
#include "engine/verify/cutter_profile.h"

namespace engine {

inline constexpr double kNotReached = std::numeric_limits<double>::infinity();

/// One XY arc move as the envelope needs it; the tip's z goes linearly with the angle from z0 to z1.
struct ArcSweep {
  double cx_mm = 0, cy_mm = 0, radius_mm = 0;
  double start_angle_rad = 0, sweep_rad = 0;  // sweep > 0 counter-clockwise (G3), < 0 clockwise (G2)
  double z0_mm = 0, z1_mm = 0;
  /// The arc of move `m` (ArcCw/ArcCcw) starting at the tip position `from_tip_mm`; equal ends = full circle.
  static ArcSweep from_move(const Vec3& from_tip_mm, const Move& m);
  /// Tip position at fraction u in [0, 1] of the arc.
  Vec3 point_mm(double u) const;
};

/// Lowest surface z of `profile` swept straight from `from_tip_mm` to `to_tip_mm`, at (qx, qy); kNotReached
/// when the cutter never covers that point. Generic for any convex profile (used for flat and bull-nose).
double line_envelope_mm(const CutterProfile& profile, double qx_mm, double qy_mm, const Vec3& from_tip_mm,
                        const Vec3& to_tip_mm);

/// Lowest surface z of `profile` swept along `arc` at (qx, qy); kNotReached when never covered.
double arc_envelope_mm(const CutterProfile& profile, double qx_mm, double qy_mm, const ArcSweep& arc);

/// The closed-form capsule of a ball swept along a straight move (the Z-map's fast path for ball cutters).
class BallLineSweep {
 public:
  BallLineSweep(double radius_mm, const Vec3& from_tip_mm, const Vec3& to_tip_mm);
  /// Lowest point of the ball at the move's start / end above (qx, qy); kNotReached outside its disc.
  double start_ball_mm(double qx_mm, double qy_mm) const { return ball_mm(c0_, qx_mm, qy_mm); }
  double end_ball_mm(double qx_mm, double qy_mm) const { return ball_mm(c1_, qx_mm, qy_mm); }
  /// Lowest point of the finite cylinder part above (qx, qy); kNotReached if none (or a vertical move).
  double cylinder_mm(double qx_mm, double qy_mm) const;
  /// The whole capsule: min of the three parts.
  double envelope_mm(double qx_mm, double qy_mm) const;
  /// Axis parameter t of the infinite cylinder's lowest point above (qx, qy) (t in [0, 1]: the cylinder part
  /// holds the capsule's lowest point there; t > 1: the end ball does); kNotReached without a cylinder.
  double t_at(double qx_mm, double qy_mm) const;
  /// The x intervals (at most 3) of the row at y where |rho| <= r and t_lo <= t_at <= t_hi (bounds may be
  /// infinite); returns their number. Exact up to rounding: callers widen them by a cell.
  int t_x_ranges(double y_mm, double t_lo, double t_hi, double x_lo_mm[3], double x_hi_mm[3]) const;
  /// t_x_ranges for 0 <= t <= 1: where the cylinder part is valid.
  int cylinder_x_ranges(double y_mm, double x_lo_mm[3], double x_hi_mm[3]) const {
    return t_x_ranges(y_mm, 0, 1, x_lo_mm, x_hi_mm);
  }
  bool has_cylinder() const { return has_cylinder_; }
  const Vec3& start_centre_mm() const { return c0_; }
  const Vec3& end_centre_mm() const { return c1_; }
  double radius_mm() const { return r_; }

 private:
  double ball_mm(const Vec3& c, double qx_mm, double qy_mm) const;
  double r_;
  Vec3 c0_, c1_;
  double a_, b_, e_;  // D = C1 - C0
  double dxy2_, dxy_, dlen_;
  bool has_cylinder_;  // false below 1e-6 mm of xy travel (plunge, retract): the balls alone, within 1e-6 mm
  double t_slope_;     // Dz / (|D| |D_xy|): t = s - t_slope_ k
  double z_slope_;     // |D| / |D_xy|:      z = C0z + s Dz - z_slope_ k
};

}  // namespace engine
