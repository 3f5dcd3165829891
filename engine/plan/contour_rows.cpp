#include "engine/plan/contour_rows.h"

#include <algorithm>
#include <cmath>

namespace engine {

Vec3 closest_on_segment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double len2 = ab.dot(ab);
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return a + ab * t;
}

// Below a guessed CL height the exact one rarely lies by more than this (a chord of a concave CL surface sags
// e^2 / 8 R above it).
constexpr double kRedropGuessMarginMm = 0.05;

namespace {

// The least margin below an interpolated guess (of rounding and of the facets' own sag between the ends).
constexpr double kInterpolatedMarginMm = 0.002;

void redrop_below(ContourPoint& p, const TipProbe& probe, double margin_mm) {
  // p's own height is a guess (a point between exact ones): searched above it less a margin first, the drop
  // skips most triangles; where the answer is lower still, the full drop. Exact either way.
  auto d = probe.drop_with_contact_above(p.cl.x, p.cl.y, p.cl.z - probe.radius_mm() - margin_mm);
  if (!d) d = probe.drop_with_contact(p.cl.x, p.cl.y);
  p.dropped = d.has_value();
  if (!d) return;
  p.cl.z = d->tip_z_mm + probe.radius_mm();
  if (d->contact_mm) p.contact = *d->contact_mm;
}

}  // namespace

void redrop(ContourPoint& p, const TipProbe& probe) { redrop_below(p, probe, kRedropGuessMarginMm); }

// Between exact ends a step d apart whose normals turn by theta, the interpolated point at t stands off the
// CL surface by t (1 - t) d theta / 2 (either way: below a convex surface, above a concave one), and its
// interpolated normal (CL - contact) / r falls short of unit length by t (1 - t) theta^2 / 2. With that
// shortfall s (in mm, r times it) the offset is at most d sqrt(2 s / r) / 4 for any t; taken twice over, with d
// the point's interval (no step of a level or a morph is longer).
void redrop_interpolated(ContourPoint& p, const TipProbe& probe) {
  const double r = probe.radius_mm();
  const double shortfall_mm = std::max(0.0, r - distance(p.cl, p.contact));
  redrop_below(p, probe, kInterpolatedMarginMm + p.interval_mm * std::sqrt(2 * shortfall_mm / r) / 2);
}

double chord_sag_mm(const ContourPoint& a, const ContourPoint& b, double radius_mm) {
  const Vec3 na = (a.cl - a.contact) * (1 / radius_mm), nb = (b.cl - b.contact) * (1 / radius_mm);
  const double angle = std::acos(std::clamp(na.dot(nb) / (na.norm() * nb.norm()), -1.0, 1.0));
  return distance(a.cl, b.cl) * angle / 8;
}

void append_split(std::vector<ContourPoint>& out, const ContourPoint& from, const ContourPoint& to, double radius_mm,
                  double sag_mm, double max_step_intervals, const TipProbe& probe) {
  constexpr int kMaxHalvings = 6;  // a step over a crease needs 2-3; the gouge guard catches whatever is left
  const auto halve = [&](const ContourPoint& a, const ContourPoint& b) {
    ContourPoint m = step_middle(a, b);
    redrop(m, probe);
    return m;
  };
  // A piece is split where it is too long, or where its chord may sag below the CL surface by more than
  // sag_mm and the surface at its middle does stand that far above it (a convex bend the gouge guard would
  // lift the chord onto; across a concave one the chord runs above the surface and stays as it is).
  const auto needs_split = [&](const ContourPoint& a, const ContourPoint& b, ContourPoint* middle) {
    const double step = std::max(distance(a.contact, b.contact), distance(a.cl, b.cl));
    if (step > max_step_intervals * std::min(a.interval_mm, b.interval_mm)) return *middle = halve(a, b), true;
    if (!(chord_sag_mm(a, b, radius_mm) > sag_mm)) return false;
    *middle = halve(a, b);
    return middle->cl.z - (a.cl.z + b.cl.z) / 2 > sag_mm;
  };
  // Depth-first halving, emitting the points in order; each entry is the end of a piece still to check from
  // `a`, with its halving depth.
  std::vector<std::pair<ContourPoint, int>> stack{{to, 0}};
  ContourPoint a = from;
  while (!stack.empty()) {
    const auto [b, depth] = stack.back();
    ContourPoint m;
    if (depth >= kMaxHalvings || !needs_split(a, b, &m)) {
      stack.pop_back();
      if (stack.empty()) break;  // b is `to`
      out.push_back(b);
      a = b;
      continue;
    }
    stack.back().second = depth + 1;
    stack.push_back({m, depth + 1});
  }
}

void split_bent_steps(ContourRow& row, double radius_mm, double sag_mm, const TipProbe& probe) {
  std::vector<ContourPoint> out;
  const std::size_t n = row.points.size();
  for (std::size_t i = 0; i < n; ++i) {
    out.push_back(row.points[i]);
    if (row.closed || i + 1 < n)
      append_split(out, row.points[i], row.points[(i + 1) % n], radius_mm, sag_mm, INFINITY, probe);
  }
  row.points = std::move(out);
  row.spurs.assign(row.points.size(), {});
}

namespace {

// Whether every point strictly between a and b lies within the tolerances of the chord a-b.
bool chord_holds(const std::vector<ContourPoint>& points, std::size_t a, std::size_t b, double rise_mm,
                 double side_mm) {
  const Vec3 pa = points[a].cl, pb = points[b].cl;
  for (std::size_t k = a + 1; k < b; ++k) {
    const Vec3 q = points[k].cl;
    const Vec3 off = q - closest_on_segment(q, pa, pb);
    if (std::abs(off.z) > rise_mm || std::hypot(off.x, off.y) > side_mm) return false;
    // The contacts too: the levels after are measured from the contacts' chords.
    const Vec3 c = points[k].contact;
    if (distance(c, closest_on_segment(c, points[a].contact, points[b].contact)) > side_mm) return false;
  }
  return true;
}

}  // namespace

std::vector<std::size_t> thinned_indices(const std::vector<ContourPoint>& row_points, bool closed,
                                         const PathThinning& thinning) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < row_points.size(); ++i) out.push_back(i);
  if (row_points.size() < 3) return out;
  std::vector<ContourPoint> points = row_points;
  if (closed) points.push_back(points.front());  // thinned as an open path round to its start
  out.assign(1, 0);
  std::size_t kept = 0;
  for (std::size_t next = 2; next <= points.size(); ++next) {
    if (next < points.size()) {
      const ContourPoint &a = points[kept], &b = points[next];
      const double longest = thinning.max_step_intervals * std::min(a.interval_mm, b.interval_mm);
      if (distance(a.cl, b.cl) <= longest && distance(a.contact, b.contact) <= longest &&
          chord_holds(points, kept, next, thinning.rise_mm, thinning.side_mm))
        continue;
    }
    kept = next - 1;  // the farthest point the chord from the last kept one reaches
    out.push_back(kept);
  }
  if (closed) out.pop_back();  // the start again
  if (closed && out.size() < 3) {
    out.clear();
    for (std::size_t i = 0; i < row_points.size(); ++i) out.push_back(i);
  }
  return out;
}

void thin_path(ContourRow& row, const PathThinning& thinning) {
  std::vector<ContourPoint> out;
  for (const std::size_t i : thinned_indices(row.points, row.closed, thinning)) out.push_back(row.points[i]);
  row.points = std::move(out);
  row.spurs.assign(row.points.size(), {});
}

ContourPoint vertex_point(const RefinedOffset& refined, TriMesh::VertexHandle v) {
  const OffsetVertexData& d = refined.vertex_data[v.idx()];
  const auto& p = refined.offset_mesh.point(v);
  return {{p[0], p[1], p[2]}, d.contact, d.interval_mm, v.idx()};
}

double reach(const ContourPoint& s, const ContourPoint& a, const ContourPoint& b) {
  const double contact_mm = distance(s.contact, closest_on_segment(s.contact, a.contact, b.contact));
  const double cl_mm = distance(s.cl, closest_on_segment(s.cl, a.cl, b.cl));
  return std::min(contact_mm, kContactJumpRatio * cl_mm) / s.interval_mm;
}

double residue_mm(const Vec3& on_design, const ContourPoint& a, const ContourPoint& b, double radius_mm) {
  return distance(on_design, closest_on_segment(on_design, a.cl, b.cl)) - radius_mm;
}

void add_loop_steps(CutStepBins& bins, const std::vector<ContourRow>& rows, std::size_t first) {
  for (std::size_t r = first; r < rows.size(); ++r) {
    const auto& pts = rows[r].points;
    const std::size_t steps = rows[r].closed ? pts.size() : pts.size() - std::min<std::size_t>(pts.size(), 1);
    for (std::uint32_t i = 0; i < steps; ++i)
      bins.add({pts[i], pts[(i + 1) % pts.size()], static_cast<std::uint32_t>(r), i, false});
  }
}

long XyCellIndex::key(double v) const { return static_cast<long>(std::floor(v / cell_)); }

void XyCellIndex::add(std::uint32_t id, double x0_mm, double x1_mm, double y0_mm, double y1_mm) {
  for (long x = key(std::min(x0_mm, x1_mm)); x <= key(std::max(x0_mm, x1_mm)); ++x)
    for (long y = key(std::min(y0_mm, y1_mm)); y <= key(std::max(y0_mm, y1_mm)); ++y) bins_[pack(x, y)].push_back(id);
}

void CutStepBins::add(const Step& s) {
  index_.add(static_cast<std::uint32_t>(steps_.size()), s.a.cl.x, s.b.cl.x, s.a.cl.y, s.b.cl.y);
  steps_.push_back(s);
}

bool CutStepBins::any_within(const ContourPoint& p, double limit, long rings) const {
  bool found = false;
  for_each_near(p, rings, [&](const Step& s) {
    found = reach(p, s.a, s.b) <= limit;
    return !found;
  });
  return found;
}

std::pair<double, const CutStepBins::Step*> CutStepBins::nearest(const ContourPoint& p, long rings) const {
  std::pair<double, const Step*> best{std::numeric_limits<double>::infinity(), nullptr};
  for_each_near(p, rings, [&](const Step& s) {
    const double r = reach(p, s.a, s.b);
    if (r < best.first) best = {r, &s};
    return true;
  });
  return best;
}

const CutStepBins::Step* CutStepBins::first_leaving_at_most(const ContourPoint& p, double radius_mm, double allowed_mm,
                                                            long rings) const {
  const Step* found = nullptr;
  for_each_near(p, rings, [&](const Step& s) {
    if (residue_mm(p.contact, s.a, s.b, radius_mm) <= allowed_mm) found = &s;
    return found == nullptr;
  });
  return found;
}

double CutStepBins::least_residue_mm(const ContourPoint& p, double radius_mm, long rings) const {
  double least = std::numeric_limits<double>::infinity();
  for_each_near(p, rings, [&](const Step& s) {
    least = std::min(least, residue_mm(p.contact, s.a, s.b, radius_mm));
    return true;
  });
  return least;
}

}  // namespace engine
