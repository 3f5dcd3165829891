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

void redrop(ContourPoint& p, const TipProbe& probe) {
  const auto d = probe.drop_with_contact(p.cl.x, p.cl.y);
  if (!d) return;
  p.cl.z = d->tip_z_mm + probe.radius_mm();
  if (d->contact_mm) p.contact = *d->contact_mm;
}

ContourPoint vertex_point(const RefinedOffset& refined, TriMesh::VertexHandle v) {
  const OffsetVertexData& d = refined.vertex_data[v.idx()];
  const auto& p = refined.offset_mesh.point(v);
  return {{p[0], p[1], p[2]}, d.contact, d.interval_mm, v.idx()};
}

double reach(const ContourPoint& s, const ContourPoint& a, const ContourPoint& b) {
  return distance(s.contact, closest_on_segment(s.contact, a.contact, b.contact)) / s.interval_mm;
}

double residue_mm(const Vec3& on_design, const ContourPoint& a, const ContourPoint& b, double radius_mm) {
  return distance(on_design, closest_on_segment(on_design, a.cl, b.cl)) - radius_mm;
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

const CutStepBins::Step* CutStepBins::first_leaving_at_most(const ContourPoint& p, double radius_mm,
                                                             double allowed_mm, long rings) const {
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
