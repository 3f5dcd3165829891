#include "engine/verify/sweep_envelope.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace engine {
namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;
constexpr double kGolden = 0.6180339887498949;

// Minimum of a function convex on [lo, hi] (golden section, both ends included).
template <typename F>
double convex_minimum(F f, double lo, double hi) {
  double best = std::min(f(lo), f(hi));
  double x1 = hi - kGolden * (hi - lo), x2 = lo + kGolden * (hi - lo);
  double f1 = f(x1), f2 = f(x2);
  for (int i = 0; i < 200 && hi - lo > 1e-13; ++i) {
    if (f1 <= f2) {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - kGolden * (hi - lo);
      f1 = f(x1);
    } else {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + kGolden * (hi - lo);
      f2 = f(x2);
    }
  }
  return std::min({best, f1, f2});
}

// Angle of `phi` past `start` in the direction of `sweep`, in [0, 2 pi).
double angle_along(double phi, double start, double sweep) {
  double rel = sweep >= 0 ? phi - start : start - phi;
  rel = std::fmod(rel, kTwoPi);
  if (rel < 0) rel += kTwoPi;
  return rel;
}

}  // namespace

ArcSweep ArcSweep::from_move(const Vec3& from_tip_mm, const Move& m) {
  ArcSweep a;
  a.cx_mm = m.arc_centre_mm.x;
  a.cy_mm = m.arc_centre_mm.y;
  const double ax = from_tip_mm.x - a.cx_mm, ay = from_tip_mm.y - a.cy_mm;
  const double bx = m.end_tip_mm.x - a.cx_mm, by = m.end_tip_mm.y - a.cy_mm;
  a.radius_mm = std::hypot(ax, ay);
  a.start_angle_rad = std::atan2(ay, ax);
  double sweep = std::atan2(ax * by - ay * bx, ax * bx + ay * by);  // CCW positive, in (-pi, pi]
  if (m.kind == MoveKind::ArcCw) sweep = -sweep;
  if (sweep <= 0) sweep += kTwoPi;  // same start and end: a full circle (as move_length_mm measures it)
  a.sweep_rad = m.kind == MoveKind::ArcCw ? -sweep : sweep;
  a.z0_mm = from_tip_mm.z;
  a.z1_mm = m.end_tip_mm.z;
  return a;
}

Vec3 ArcSweep::point_mm(double u) const {
  const double angle = start_angle_rad + u * sweep_rad;
  return {cx_mm + radius_mm * std::cos(angle), cy_mm + radius_mm * std::sin(angle), z0_mm + u * (z1_mm - z0_mm)};
}

double line_envelope_mm(const CutterProfile& profile, double qx_mm, double qy_mm, const Vec3& from_tip_mm,
                        const Vec3& to_tip_mm) {
  const double r = profile.radius_mm();
  const double wx = qx_mm - from_tip_mm.x, wy = qy_mm - from_tip_mm.y;
  const double a = to_tip_mm.x - from_tip_mm.x, b = to_tip_mm.y - from_tip_mm.y, e = to_tip_mm.z - from_tip_mm.z;
  const double w2 = wx * wx + wy * wy, dxy2 = a * a + b * b;
  if (dxy2 < 1e-24) {  // plunge or retract: the distance is the same all along
    if (w2 > r * r) return kNotReached;
    return std::min(from_tip_mm.z, to_tip_mm.z) + profile.height_mm(std::sqrt(w2));
  }
  const double g = wx * a + wy * b;
  const double disc = g * g - dxy2 * (w2 - r * r);  // d(t)^2 = r^2 at t = (g -+ sqrt(disc)) / dxy2
  if (disc < 0) return kNotReached;
  const double root = std::sqrt(disc);
  const double lo = std::max(0.0, (g - root) / dxy2), hi = std::min(1.0, (g + root) / dxy2);
  if (lo > hi) return kNotReached;
  const auto f = [&](double t) {
    const double dx = wx - t * a, dy = wy - t * b;
    return from_tip_mm.z + t * e + profile.height_mm(std::sqrt(dx * dx + dy * dy));
  };
  return convex_minimum(f, lo, hi);
}

double arc_envelope_mm(const CutterProfile& profile, double qx_mm, double qy_mm, const ArcSweep& arc) {
  const double r = profile.radius_mm();
  const double sx = qx_mm - arc.cx_mm, sy = qy_mm - arc.cy_mm;
  const double s = std::hypot(sx, sy);
  if (s > arc.radius_mm + r || s < arc.radius_mm - r) return kNotReached;
  const double span = std::abs(arc.sweep_rad);
  const auto distance_at = [&](double u) {
    const Vec3 p = arc.point_mm(u);
    return std::hypot(qx_mm - p.x, qy_mm - p.y);
  };
  if (std::abs(arc.z1_mm - arc.z0_mm) < 1e-12) {
    const double phi = std::atan2(sy, sx);
    const double along = angle_along(phi, arc.start_angle_rad, arc.sweep_rad);
    const double d = along <= span ? std::abs(s - arc.radius_mm) : std::min(distance_at(0), distance_at(1));
    return d > r ? kNotReached : arc.z0_mm + profile.height_mm(d);
  }
  // Helical: only the angles within reach of q matter (|angle - phi| <= w, from the triangle s, rho, r);
  // sample them, then refine around the best sample.
  const auto f = [&](double u) {
    const double d = distance_at(u);
    return d > r ? kNotReached : arc.z0_mm + u * (arc.z1_mm - arc.z0_mm) + profile.height_mm(d);
  };
  double best = kNotReached;
  const auto minimise_on = [&](double along_lo, double along_hi) {
    along_lo = std::max(0.0, along_lo);
    along_hi = std::min(span, along_hi);
    if (along_lo > along_hi) return;
    const double u_lo = along_lo / span, u_hi = along_hi / span;
    const int samples =
        std::clamp(static_cast<int>(std::ceil((along_hi - along_lo) * arc.radius_mm / 0.02)) + 8, 8, 20000);
    int best_k = -1;
    double local = kNotReached;
    for (int k = 0; k <= samples; ++k) {
      const double value = f(u_lo + (u_hi - u_lo) * k / samples);
      if (value < local) {
        local = value;
        best_k = k;
      }
    }
    if (best_k < 0) return;
    const double lo = u_lo + (u_hi - u_lo) * std::max(0, best_k - 1) / samples;
    const double hi = u_lo + (u_hi - u_lo) * std::min(samples, best_k + 1) / samples;
    best = std::min({best, local, convex_minimum(f, lo, hi)});
  };
  if (s < 1e-12 || arc.radius_mm < 1e-12) {
    minimise_on(0, span);
    return best;
  }
  const double cos_w = (s * s + arc.radius_mm * arc.radius_mm - r * r) / (2 * s * arc.radius_mm);
  const double w = std::acos(std::clamp(cos_w, -1.0, 1.0)) + 1e-9;
  const double along = angle_along(std::atan2(sy, sx), arc.start_angle_rad, arc.sweep_rad);
  if (w >= std::numbers::pi) {
    minimise_on(0, span);
  } else {
    for (int turn = -1; turn <= 1; ++turn) minimise_on(along - w + turn * kTwoPi, along + w + turn * kTwoPi);
  }
  return best;
}

BallLineSweep::BallLineSweep(double radius_mm, const Vec3& from_tip_mm, const Vec3& to_tip_mm)
    : r_(radius_mm), c0_(from_tip_mm + Vec3{0, 0, radius_mm}), c1_(to_tip_mm + Vec3{0, 0, radius_mm}) {
  a_ = c1_.x - c0_.x;
  b_ = c1_.y - c0_.y;
  e_ = c1_.z - c0_.z;
  dxy2_ = a_ * a_ + b_ * b_;
  dxy_ = std::sqrt(dxy2_);
  dlen_ = std::sqrt(dxy2_ + e_ * e_);
  // Below 1e-6 mm of xy travel the cylinder's lowest point is within 1e-6 mm of the lower end ball's, and the
  // closed form would cancel large terms: the balls alone are used.
  has_cylinder_ = dxy_ > 1e-6;
  t_slope_ = has_cylinder_ ? e_ / (dlen_ * dxy_) : 0;
  z_slope_ = has_cylinder_ ? dlen_ / dxy_ : 0;
}

double BallLineSweep::ball_mm(const Vec3& c, double qx_mm, double qy_mm) const {
  const double dx = qx_mm - c.x, dy = qy_mm - c.y;
  const double k2 = r_ * r_ - dx * dx - dy * dy;
  return k2 < 0 ? kNotReached : c.z - std::sqrt(k2);
}

double BallLineSweep::cylinder_mm(double qx_mm, double qy_mm) const {
  if (!has_cylinder_) return kNotReached;
  const double wx = qx_mm - c0_.x, wy = qy_mm - c0_.y;
  const double s = (wx * a_ + wy * b_) / dxy2_;
  const double rho = (a_ * wy - b_ * wx) / dxy_;
  const double k2 = r_ * r_ - rho * rho;
  if (k2 < 0) return kNotReached;
  const double k = std::sqrt(k2);
  const double t = s - t_slope_ * k;
  if (t < 0 || t > 1) return kNotReached;
  return c0_.z + s * e_ - z_slope_ * k;
}

double BallLineSweep::t_at(double qx_mm, double qy_mm) const {
  if (!has_cylinder_) return kNotReached;
  const double wx = qx_mm - c0_.x, wy = qy_mm - c0_.y;
  const double rho = (a_ * wy - b_ * wx) / dxy_;
  return (wx * a_ + wy * b_) / dxy2_ - t_slope_ * std::sqrt(std::max(0.0, r_ * r_ - rho * rho));
}

double BallLineSweep::envelope_mm(double qx_mm, double qy_mm) const {
  return std::min({start_ball_mm(qx_mm, qy_mm), end_ball_mm(qx_mm, qy_mm), cylinder_mm(qx_mm, qy_mm)});
}

int BallLineSweep::t_x_ranges(double y_mm, double t_lo, double t_hi, double x_lo_mm[3], double x_hi_mm[3]) const {
  if (!has_cylinder_) return 0;
  // Along a row, with x' = x - C0x: rho = rho0 + rho1 x', s = s0 + s1 x' (both linear), k = sqrt(r^2 - rho^2)
  // and t = s - tau k. Wanted: |rho| <= r and t_lo <= t <= t_hi; t = c is, squared,
  //   (s0 - c + s1 x')^2 = tau^2 (r^2 - (rho0 + rho1 x')^2), a quadratic in x'.
  // Its roots (c = t_lo and c = t_hi) cut the |rho| <= r interval into pieces, each in or out as a whole.
  const double wy = y_mm - c0_.y;
  const double rho0 = a_ * wy / dxy_, rho1 = -b_ / dxy_;
  const double s0 = wy * b_ / dxy2_, s1 = a_ / dxy2_;
  const double tau = t_slope_;
  double lo = -std::numeric_limits<double>::infinity(), hi = std::numeric_limits<double>::infinity();
  if (std::abs(rho1) < 1e-300) {
    if (std::abs(rho0) > r_) return 0;
  } else {
    lo = (-r_ - rho0) / rho1;
    hi = (r_ - rho0) / rho1;
    if (lo > hi) std::swap(lo, hi);
  }
  if (!std::isfinite(lo)) {  // rho constant along the row: t is linear in x', bounded by s alone
    const double k = std::sqrt(std::max(0.0, r_ * r_ - rho0 * rho0));
    if (std::abs(s1) < 1e-300) return 0;
    double x1 = (t_lo + tau * k - s0) / s1, x2 = (t_hi + tau * k - s0) / s1;
    if (x1 > x2) std::swap(x1, x2);
    x_lo_mm[0] = c0_.x + x1;
    x_hi_mm[0] = c0_.x + x2;
    return 1;
  }
  double cuts[6] = {lo, hi};
  int n = 2;
  for (const double c : {t_lo, t_hi}) {
    if (!std::isfinite(c)) continue;
    const double qa = s1 * s1 + tau * tau * rho1 * rho1;
    const double qb = 2 * (s1 * (s0 - c) + tau * tau * rho0 * rho1);
    const double qc = (s0 - c) * (s0 - c) - tau * tau * (r_ * r_ - rho0 * rho0);
    if (qa < 1e-300) continue;
    // A double root (t linear in x when tau = 0) may round to a negative discriminant: keep it. A cut that
    // is not a crossing only splits a piece in two, both judged by their midpoints.
    const double root = std::sqrt(std::max(0.0, qb * qb - 4 * qa * qc));
    for (const double x : {(-qb - root) / (2 * qa), (-qb + root) / (2 * qa)}) {
      if (x > lo && x < hi) cuts[n++] = x;
    }
  }
  for (int k = 1; k < n; ++k) {  // insertion sort of at most 6 values
    for (int m = k; m > 0 && cuts[m - 1] > cuts[m]; --m) std::swap(cuts[m - 1], cuts[m]);
  }
  int count = 0;
  for (int k = 0; k + 1 < n; ++k) {
    const double mid = 0.5 * (cuts[k] + cuts[k + 1]);
    const double rho = rho0 + rho1 * mid;
    const double t = s0 + s1 * mid - tau * std::sqrt(std::max(0.0, r_ * r_ - rho * rho));
    if (t < t_lo || t > t_hi) continue;
    if (count > 0 && x_hi_mm[count - 1] >= c0_.x + cuts[k]) {  // touching pieces merge
      x_hi_mm[count - 1] = c0_.x + cuts[k + 1];
    } else if (count < 3) {
      x_lo_mm[count] = c0_.x + cuts[k];
      x_hi_mm[count] = c0_.x + cuts[k + 1];
      ++count;
    }
  }
  return count;
}

}  // namespace engine
