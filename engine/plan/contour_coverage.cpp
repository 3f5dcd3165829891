#include "engine/plan/contour_coverage.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace engine {
namespace {

constexpr int kCoarseSamplesPerEdge = 6;
constexpr int kFineSamplesPerEdge = 16;
constexpr double kFineMargin = 0.04;           // intervals below the limit at which a face is sampled finely
constexpr double kSpurAim = 0.7;               // a spur ends this fraction of the limit short of its point
constexpr double kAnchorSlackIntervals = 0.3;  // row points this much farther than the nearest may start a spur

struct FaceCorners {
  ContourPoint corner[3];
  double interval_mm = 0;  // the smallest of the three
};

template <class Visit>
void for_face_samples(const FaceCorners& f, int n, Visit&& visit) {
  for (int i = 0; i <= n; ++i)
    for (int j = 0; i + j <= n; ++j) {
      const double u = static_cast<double>(i) / n, v = static_cast<double>(j) / n, w = 1 - u - v;
      const ContourPoint& a = f.corner[0];
      const ContourPoint& b = f.corner[1];
      const ContourPoint& c = f.corner[2];
      const ContourPoint p{a.cl * w + b.cl * u + c.cl * v, a.contact * w + b.contact * u + c.contact * v, f.interval_mm,
                           w >= u && w >= v ? a.vertex : (u >= v ? b.vertex : c.vertex)};
      if (!visit(p)) return;
    }
}

// The end of a spur from `from` towards `u`: kSpurAim x limit short of u, or u itself when nearer.
ContourPoint spur_tip(const ContourPoint& from, const ContourPoint& u, double limit) {
  const double gap = distance(from.contact, u.contact) / u.interval_mm;
  if (!(gap > kSpurAim * limit)) return u;
  const double t = 1 - kSpurAim * limit / gap;
  return {from.cl + (u.cl - from.cl) * t, from.contact + (u.contact - from.contact) * t,
          std::min(from.interval_mm, u.interval_mm), u.vertex};
}

struct SpurChoice {
  std::uint32_t row = 0, anchor = 0;
  ContourPoint tip;
  std::size_t covers = 0;
  double length = std::numeric_limits<double>::infinity();
};

}  // namespace

CutStepBins row_step_bins(const std::vector<ContourRow>& rows, double max_interval_mm) {
  CutStepBins bins(max_interval_mm / 2);
  for (std::uint32_t r = 0; r < rows.size(); ++r) {
    const auto& pts = rows[r].points;
    for (std::uint32_t i = 0; i < pts.size(); ++i) bins.add({pts[i], pts[(i + 1) % pts.size()], r, i, false});
  }
  return bins;
}

std::vector<std::pair<double, ContourPoint>> uncovered_points(const RefinedOffset& refined, const CutStepBins& bins,
                                                              double limit, unsigned threads) {
  const TriMesh& mesh = refined.offset_mesh;
  std::vector<std::vector<std::pair<double, ContourPoint>>> found(std::max(1u, threads));
  parallel_for(mesh.n_faces(), threads, [&](std::size_t face, unsigned worker) {
    const TriMesh::FaceHandle f(static_cast<int>(face));
    if (mesh.status(f).deleted()) return;
    FaceCorners corners;
    int k = 0;
    for (const auto v : mesh.fv_range(f))
      if (k < 3) corners.corner[k++] = vertex_point(refined, v);
    if (k != 3) return;
    corners.interval_mm =
        std::min({corners.corner[0].interval_mm, corners.corner[1].interval_mm, corners.corner[2].interval_mm});
    bool near_limit = false;
    for_face_samples(corners, kCoarseSamplesPerEdge, [&](const ContourPoint& p) {
      near_limit = !bins.any_within(p, limit - kFineMargin, 1);
      return !near_limit;
    });
    if (!near_limit) return;
    for_face_samples(corners, kFineSamplesPerEdge, [&](const ContourPoint& p) {
      if (!bins.any_within(p, limit, 1)) found[worker].push_back({bins.nearest(p, 4).first, p});
      return true;
    });
  });
  std::vector<std::pair<double, ContourPoint>> open;
  for (auto& part : found) open.insert(open.end(), part.begin(), part.end());
  // Farthest first; ties by position, so the plan does not depend on how the faces were shared out.
  std::sort(open.begin(), open.end(), [](const auto& a, const auto& b) {
    if (a.first != b.first) return a.first > b.first;
    if (a.second.cl.x != b.second.cl.x) return a.second.cl.x < b.second.cl.x;
    return a.second.cl.y < b.second.cl.y;
  });
  return open;
}

std::size_t add_coverage_spurs(std::vector<ContourRow>& rows, CutStepBins& bins,
                               const std::vector<std::pair<double, ContourPoint>>& open, double limit,
                               const TipProbe& probe) {
  XyCellIndex nearby(bins.cell_mm());  // the open points, to find those around a spur
  for (std::size_t q = 0; q < open.size(); ++q) {
    const Vec3& at = open[q].second.cl;
    nearby.add(static_cast<std::uint32_t>(q), at.x, at.x, at.y, at.y);
  }
  std::vector<char> covered(open.size(), 0);
  std::size_t spurs = 0;
  for (std::size_t k = 0; k < open.size(); ++k) {
    if (covered[k]) continue;
    ContourPoint u = open[k].second;
    if (bins.any_within(u, limit, 1)) continue;  // covered by a spur added since
    redrop(u, probe);                            // the interpolated contact is an estimate: judge by the exact one
    const double r = bins.nearest(u, 4).first;
    if (r <= limit || !std::isfinite(r)) continue;
    // The open points around u, and of the row points near it the one whose spur covers most of them (the
    // corner of the inner level, for a corner gap), then the shortest.
    std::vector<std::size_t> around;
    nearby.for_each_near(u.cl.x, u.cl.y, 1, [&](std::uint32_t q) {
      if (!covered[q]) around.push_back(q);
      return true;
    });
    SpurChoice best;
    bins.for_each_near(u, 4, [&](const CutStepBins::Step& s) {
      if (s.spur) return true;
      const ContourPoint& from = s.a;
      if (distance(from.contact, u.contact) / u.interval_mm > r + kAnchorSlackIntervals) return true;
      const ContourPoint tip = spur_tip(from, u, limit);
      std::size_t covers = 0;
      for (const std::size_t q : around) covers += reach(open[q].second, from, tip) <= limit;
      const double length = distance(from.cl, tip.cl);
      if (covers > best.covers || (covers == best.covers && length < best.length))
        best = {s.row, s.anchor, tip, covers, length};
      return true;
    });
    if (!std::isfinite(best.length)) continue;
    redrop(best.tip, probe);
    ContourRow& row = rows[best.row];
    const ContourPoint& from = row.points[best.anchor];
    row.spurs[best.anchor].push_back(best.tip);
    bins.add({from, best.tip, best.row, best.anchor, true});
    for (const std::size_t q : around)
      if (reach(open[q].second, from, best.tip) <= limit) covered[q] = 1;
    ++spurs;
  }
  return spurs;
}

}  // namespace engine
