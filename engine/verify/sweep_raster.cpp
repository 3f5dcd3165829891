#include "engine/verify/sweep_raster.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

namespace engine {
namespace {

// Column ranges [i0, i1] of `g` for the x intervals lo/hi, each widened by a cell (rounding at the ends).
struct ColumnRanges {
  int count = 0;
  int i0[3], i1[3];
};

ColumnRanges columns_of(const ZMapGrid& g, const double* lo, const double* hi, int pieces) {
  ColumnRanges c;
  for (int k = 0; k < pieces && c.count < 3; ++k) {
    if (g.columns_within(lo[k] - g.cell_mm, hi[k] + g.cell_mm, c.i0[c.count], c.i1[c.count])) ++c.count;
  }
  return c;
}

// Intersection of two sorted lists of disjoint intervals (at most 3 each), into out (at most 3 kept).
int intersect(const double* alo, const double* ahi, int na, const double* blo, const double* bhi, int nb, double* olo,
              double* ohi) {
  int n = 0;
  for (int i = 0; i < na; ++i) {
    for (int j = 0; j < nb; ++j) {
      const double lo = std::max(alo[i], blo[j]), hi = std::min(ahi[i], bhi[j]);
      if (lo <= hi && n < 3) {
        olo[n] = lo;
        ohi[n] = hi;
        ++n;
      }
    }
  }
  return n;
}

// Closed-form ball on a straight move, row by row: the cylinder where it holds the lowest point, the end
// ball only where neither this move's cylinder nor the next one's does (t >= 1 here and t <= 0 there).
void raster_ball_line(ZMap& map, double radius_mm, const SweepPrimitive& p, const SweepPrimitive* next,
                      const RowBand& band) {
  const ZMapGrid& g = map.grid();
  const BallLineSweep sweep(radius_mm, p.from_tip_mm, p.to_tip_mm);
  std::optional<BallLineSweep> next_sweep;
  if (next != nullptr && next->shape == SweepPrimitive::Shape::Line && !next->starts_chain) {
    next_sweep.emplace(radius_mm, next->from_tip_mm, next->to_tip_mm);
    if (!next_sweep->has_cylinder()) next_sweep.reset();
  }
  const Vec3& c0 = sweep.start_centre_mm();
  const Vec3& c1 = sweep.end_centre_mm();
  const double r2 = radius_mm * radius_mm;
  const double inf = std::numeric_limits<double>::infinity();
  int j0 = 0, j1 = 0;
  if (!g.rows_within(std::min(c0.y, c1.y) - radius_mm, std::max(c0.y, c1.y) + radius_mm, j0, j1)) return;
  const auto cut_ball = [&](const Vec3& c, std::size_t row, double y, const ColumnRanges& cols) {
    const double dy = y - c.y, half2 = r2 - dy * dy;
    for (int k = 0; k < cols.count; ++k) {
      for (int i = cols.i0[k]; i <= cols.i1[k]; ++i) {
        const double dx = g.x_mm(i) - c.x, k2 = half2 - dx * dx;
        if (k2 >= 0) map.lower(row + i, c.z - std::sqrt(k2), p.rapid);
      }
    }
  };
  for (int j = j0; j <= j1; ++j) {
    if (!band.owns(j)) continue;
    const double y = g.y_mm(j);
    const std::size_t row = g.index(0, j);
    double lo[3], hi[3], lo2[3], hi2[3], both_lo[3], both_hi[3];
    // End ball.
    const double dy1 = y - c1.y;
    if (dy1 * dy1 <= r2) {
      const double half = std::sqrt(r2 - dy1 * dy1);
      double disc_lo[1] = {c1.x - half}, disc_hi[1] = {c1.x + half};
      int n = 1;
      if (sweep.has_cylinder()) {
        const int a = sweep.t_x_ranges(y, 1, inf, lo, hi);
        n = intersect(disc_lo, disc_hi, 1, lo, hi, a, both_lo, both_hi);
        if (next_sweep) {
          const int b = next_sweep->t_x_ranges(y, -inf, 0, lo2, hi2);
          std::copy(both_lo, both_lo + n, lo);
          std::copy(both_hi, both_hi + n, hi);
          n = intersect(lo, hi, n, lo2, hi2, b, both_lo, both_hi);
        }
      } else {
        both_lo[0] = disc_lo[0];
        both_hi[0] = disc_hi[0];
      }
      cut_ball(c1, row, y, columns_of(g, both_lo, both_hi, n));
    }
    // Start ball, for a move that starts a chain (elsewhere it is the previous move's end ball).
    const double dy0 = y - c0.y;
    if (p.starts_chain && dy0 * dy0 <= r2) {
      const double half = std::sqrt(r2 - dy0 * dy0);
      const double disc_lo[1] = {c0.x - half}, disc_hi[1] = {c0.x + half};
      cut_ball(c0, row, y, columns_of(g, disc_lo, disc_hi, 1));
    }
    // Cylinder.
    const ColumnRanges cols = columns_of(g, lo, hi, sweep.cylinder_x_ranges(y, lo, hi));
    for (int k = 0; k < cols.count; ++k) {
      for (int i = cols.i0[k]; i <= cols.i1[k]; ++i) {
        const double z = sweep.cylinder_mm(g.x_mm(i), y);
        if (z != kNotReached) map.lower(row + i, z, p.rapid);
      }
    }
  }
}

// Any profile, straight or arc: the generic envelope over the bounding box of the move widened by the radius.
void raster_generic(ZMap& map, const CutterProfile& profile, const SweepPrimitive& p, const RowBand& band) {
  const ZMapGrid& g = map.grid();
  const double r = profile.radius_mm();
  double x_lo = std::min(p.from_tip_mm.x, p.to_tip_mm.x), x_hi = std::max(p.from_tip_mm.x, p.to_tip_mm.x);
  double y_lo = std::min(p.from_tip_mm.y, p.to_tip_mm.y), y_hi = std::max(p.from_tip_mm.y, p.to_tip_mm.y);
  if (p.shape == SweepPrimitive::Shape::Arc) {  // the arc's ends plus the axis crossings it sweeps through
    for (int quadrant = -8; quadrant <= 8; ++quadrant) {
      const double angle = quadrant * std::numbers::pi / 2;
      const double along = (angle - p.arc.start_angle_rad) / p.arc.sweep_rad;  // fraction of the arc
      if (along < 0 || along > 1) continue;
      const Vec3 q = p.arc.point_mm(along);
      x_lo = std::min(x_lo, q.x);
      x_hi = std::max(x_hi, q.x);
      y_lo = std::min(y_lo, q.y);
      y_hi = std::max(y_hi, q.y);
    }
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

void raster_sweep(ZMap& map, const CutterProfile& profile, const SweepPrimitive& p, const SweepPrimitive* next,
                  const RowBand& band) {
  const double ball = profile.ball_radius_mm();
  if (ball > 0 && p.shape == SweepPrimitive::Shape::Line) {
    raster_ball_line(map, ball, p, next, band);
  } else {
    raster_generic(map, profile, p, band);
  }
}

}  // namespace engine
