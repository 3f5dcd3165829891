#include "engine/verify/sweep_raster.h"

#include <algorithm>
#include <cmath>

namespace engine {
namespace {

// Closed-form ball on a straight move, row by row.
void raster_ball_line(ZMap& map, double radius_mm, const SweepPrimitive& p, const RowBand& band) {
  const ZMapGrid& g = map.grid();
  const BallLineSweep sweep(radius_mm, p.from_tip_mm, p.to_tip_mm);
  const Vec3& c0 = sweep.start_centre_mm();
  const Vec3& c1 = sweep.end_centre_mm();
  const double r2 = radius_mm * radius_mm;
  int j0 = 0, j1 = 0;
  if (!g.rows_within(std::min(c0.y, c1.y) - radius_mm, std::max(c0.y, c1.y) + radius_mm, j0, j1)) return;
  const auto cut_disc = [&](const Vec3& c, int j, double y) {
    const double dy = y - c.y, half2 = r2 - dy * dy;
    if (half2 < 0) return;
    const double half = std::sqrt(half2);
    int i0 = 0, i1 = 0;
    if (!g.columns_within(c.x - half, c.x + half, i0, i1)) return;
    const std::size_t row = g.index(0, j);
    for (int i = i0; i <= i1; ++i) {
      const double dx = g.x_mm(i) - c.x;
      map.lower(row + i, c.z - std::sqrt(std::max(0.0, half2 - dx * dx)), p.rapid);
    }
  };
  for (int j = j0; j <= j1; ++j) {
    if (!band.owns(j)) continue;
    const double y = g.y_mm(j);
    cut_disc(c1, j, y);
    if (p.starts_chain) cut_disc(c0, j, y);
    double x_lo = 0, x_hi = 0;
    int i0 = 0, i1 = 0;
    if (!sweep.cylinder_x_range(y, x_lo, x_hi) || !g.columns_within(x_lo, x_hi, i0, i1)) continue;
    const std::size_t row = g.index(0, j);
    for (int i = i0; i <= i1; ++i) {
      const double z = sweep.cylinder_mm(g.x_mm(i), y);
      if (z != kNotReached) map.lower(row + i, z, p.rapid);
    }
  }
}

// Any profile, straight or arc: the generic envelope over the bounding box of the move widened by the radius.
void raster_generic(ZMap& map, const CutterProfile& profile, const SweepPrimitive& p, const RowBand& band) {
  const ZMapGrid& g = map.grid();
  const double r = profile.radius_mm();
  double x_lo = std::min(p.from_tip_mm.x, p.to_tip_mm.x), x_hi = std::max(p.from_tip_mm.x, p.to_tip_mm.x);
  double y_lo = std::min(p.from_tip_mm.y, p.to_tip_mm.y), y_hi = std::max(p.from_tip_mm.y, p.to_tip_mm.y);
  if (p.shape == SweepPrimitive::Shape::Arc) {  // the whole circle bounds the arc (cheap, conservative)
    x_lo = std::min(x_lo, p.arc.cx_mm - p.arc.radius_mm);
    x_hi = std::max(x_hi, p.arc.cx_mm + p.arc.radius_mm);
    y_lo = std::min(y_lo, p.arc.cy_mm - p.arc.radius_mm);
    y_hi = std::max(y_hi, p.arc.cy_mm + p.arc.radius_mm);
  }
  int i0 = 0, i1 = 0, j0 = 0, j1 = 0;
  if (!g.columns_within(x_lo - r, x_hi + r, i0, i1) || !g.rows_within(y_lo - r, y_hi + r, j0, j1)) return;
  for (int j = j0; j <= j1; ++j) {
    if (!band.owns(j)) continue;
    const double y = g.y_mm(j);
    const std::size_t row = g.index(0, j);
    for (int i = i0; i <= i1; ++i) {
      const double x = g.x_mm(i);
      const double z = p.shape == SweepPrimitive::Shape::Arc
                           ? arc_envelope_mm(profile, x, y, p.arc)
                           : line_envelope_mm(profile, x, y, p.from_tip_mm, p.to_tip_mm);
      if (z != kNotReached) map.lower(row + i, z, p.rapid);
    }
  }
}

}  // namespace

void raster_sweep(ZMap& map, const CutterProfile& profile, const SweepPrimitive& p, const RowBand& band) {
  const double ball = profile.ball_radius_mm();
  if (ball > 0 && p.shape == SweepPrimitive::Shape::Line) {
    raster_ball_line(map, ball, p, band);
  } else {
    raster_generic(map, profile, p, band);
  }
}

}  // namespace engine
