#include "engine/plan/spiral_morph.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace engine {
namespace {

// Feet that skip more of the outer loop than twice the inner step plus this share of a cell turn a corner.
constexpr double kCornerSlackOfCell = 0.1;

struct Foot {
  ContourPoint point;
  double param = 0;
  std::uint32_t step = 0;  // outer's step it lies on
};

// The nearest point of outer's steps to `q` (CL distance), with its parameter; the bins hold step indices.
Foot foot_on(const SpiralRing& outer, const XyCellIndex& bins, const ContourPoint& q) {
  const std::size_t n = outer.points.size();
  double best = std::numeric_limits<double>::infinity();
  Foot foot{outer.points.front(), 0};
  const auto consider = [&](std::uint32_t i) {
    const ContourPoint& a = outer.points[i];
    const ContourPoint& b = outer.points[(i + 1) % n];
    const Vec3 ab = b.cl - a.cl;
    const double len2 = ab.dot(ab);
    const double t = len2 > 0 ? std::clamp((q.cl - a.cl).dot(ab) / len2, 0.0, 1.0) : 0.0;
    const Vec3 at = a.cl + ab * t;
    const double d = distance(at, q.cl);
    if (d < best) {
      best = d;
      const double pb = i + 1 < n ? outer.param[i + 1] : 1.0;
      foot.point = {at, a.contact + (b.contact - a.contact) * t, std::min(a.interval_mm, b.interval_mm),
                    t < 0.5 ? a.vertex : b.vertex};
      foot.param = outer.param[i] + (pb - outer.param[i]) * t;
      foot.step = i;
    }
    return true;
  };
  // Rings grow until a step is found and no nearer one can lie beyond them.
  for (long rings = 1; rings <= 64; rings *= 2) {
    bins.for_each_near(q.cl.x, q.cl.y, rings, consider);
    if (best <= rings * bins.cell_mm()) return foot;
  }
  for (std::uint32_t i = 0; i < n; ++i) consider(i);
  return foot;
}

// Sum of the parameter's rises and falls round the loop, wrap excluded: a loop running against the outer
// one has its parameter fall almost everywhere.
bool runs_against(const std::vector<double>& param) {
  double rises = 0, falls = 0;
  for (std::size_t j = 0; j < param.size(); ++j) {
    const double d = param[(j + 1) % param.size()] - param[j];
    if (std::abs(d) > 0.5) continue;  // the wrap
    (d >= 0 ? rises : falls) += std::abs(d);
  }
  return falls > rises;
}

}  // namespace

SpiralRing ring_from_start(const std::vector<ContourPoint>& loop, std::size_t start) {
  SpiralRing ring;
  const std::size_t n = loop.size();
  for (std::size_t k = 0; k < n; ++k) ring.points.push_back(loop[(start + k) % n]);
  double total = 0;
  std::vector<double> along(n, 0);
  for (std::size_t k = 0; k < n; ++k) {
    along[k] = total;
    total += distance(ring.points[k].cl, ring.points[(k + 1) % n].cl);
  }
  for (std::size_t k = 0; k < n; ++k) ring.param.push_back(total > 0 ? along[k] / total : 0.0);
  return ring;
}

SpiralRing inherit_ring(const SpiralRing& outer, const std::vector<ContourPoint>& inner, double cell_mm,
                        std::vector<ContourPoint>* feet) {
  XyCellIndex bins(cell_mm);
  const std::size_t n = outer.points.size();
  for (std::uint32_t i = 0; i < n; ++i) {
    const Vec3& a = outer.points[i].cl;
    const Vec3& b = outer.points[(i + 1) % n].cl;
    bins.add(i, a.x, b.x, a.y, b.y);
  }
  std::vector<ContourPoint> loop = inner;
  std::vector<Foot> found;
  for (const ContourPoint& q : loop) found.push_back(foot_on(outer, bins, q));
  std::vector<double> param;
  for (const Foot& f : found) param.push_back(f.param);
  if (runs_against(param)) {
    std::reverse(loop.begin(), loop.end());
    std::reverse(found.begin(), found.end());
    std::reverse(param.begin(), param.end());
  }
  // Restart after the largest fall of the parameter: the wrap from about 1 to about 0.
  const std::size_t m = loop.size();
  std::size_t start = 0;
  double largest_fall = -std::numeric_limits<double>::infinity();
  for (std::size_t j = 0; j < m; ++j) {
    const double fall = param[(j + m - 1) % m] - param[j];
    if (fall > largest_fall) largest_fall = fall, start = j;
  }
  SpiralRing ring;
  feet->clear();
  double w = 0;
  const auto add = [&](const ContourPoint& q, const ContourPoint& foot, double p) {
    // Non-decreasing; a point past the wrap again (noise at the start) keeps the last value.
    if (!(!ring.points.empty() && p < 0.5 && w > 0.5)) w = std::max(w, p);
    ring.points.push_back(q);
    ring.param.push_back(std::min(w, std::nextafter(1.0, 0.0)));
    feet->push_back(foot);
  };
  // The wrap, before the first foot: the outer loop's start and corners up to that foot (w from 0).
  if (found[start].param < 0.5)
    for (std::uint32_t i = 0; i <= found[start].step && i < n; ++i)
      if (outer.param[i] < found[start].param) add(loop[start], outer.points[i], outer.param[i]);
  for (std::size_t k = 0; k < m; ++k) {
    const std::size_t j = (start + k) % m;
    add(loop[j], found[j].point, found[j].param);
    if (k + 1 == m) {
      // The wrap: the outer loop's corners after the last foot, up to its start (where w reaches 1).
      const Foot& last = found[j];
      for (std::uint32_t i = last.step + 1; i < n; ++i)
        if (outer.param[i] > last.param) add(loop[j], outer.points[i], outer.param[i]);
      break;
    }
    // Where the feet of two neighbours skip over corners of the outer loop (the inner loop's corner is as
    // near two sides of the outer one), those corners are paired with the nearer neighbour: the morph then
    // turns the corner as both loops do, instead of cutting across it.
    const std::size_t next = (start + k + 1) % m;
    const Foot& a = found[j];
    const Foot& b = found[next];
    if (!(b.param > a.param)) continue;  // feet standing still or going back (noise) skip no corner
    const double step_mm = distance(loop[j].cl, loop[next].cl);
    double skipped_mm = 0;
    std::vector<std::uint32_t> corners;
    for (std::uint32_t i = (a.step + 1) % n; i != (b.step + 1) % n && corners.size() < n / 2; i = (i + 1) % n) {
      corners.push_back(i);
      if (corners.size() == 1)
        skipped_mm += distance(a.point.cl, outer.points[i].cl);
      else
        skipped_mm += distance(outer.points[corners[corners.size() - 2]].cl, outer.points[i].cl);
    }
    if (corners.empty() || corners.size() >= n / 2) continue;
    skipped_mm += distance(outer.points[corners.back()].cl, b.point.cl);
    if (!(skipped_mm > 2 * step_mm + kCornerSlackOfCell * cell_mm)) continue;
    for (const std::uint32_t i : corners) {
      const ContourPoint& c = outer.points[i];
      const ContourPoint& q = distance(c.cl, loop[j].cl) <= distance(c.cl, loop[next].cl) ? loop[j] : loop[next];
      add(q, c, outer.param[i]);
    }
  }
  return ring;
}

std::vector<ContourPoint> morph_revolution(const SpiralRing& inner, const std::vector<ContourPoint>& feet) {
  std::vector<ContourPoint> out;
  out.reserve(inner.points.size());
  for (std::size_t k = 0; k < inner.points.size(); ++k) {
    const ContourPoint& q = inner.points[k];
    const ContourPoint& f = feet[k];
    const double w = inner.param[k];
    out.push_back({f.cl + (q.cl - f.cl) * w, f.contact + (q.contact - f.contact) * w,
                   std::min(f.interval_mm, q.interval_mm), w < 0.5 ? f.vertex : q.vertex});
  }
  // w reaches 1 at the inner loop's start: the revolution ends on it, where the next begins.
  if (!inner.points.empty()) out.push_back(inner.points.front());
  return out;
}

}  // namespace engine
