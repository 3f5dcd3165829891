#include "engine/plan/contour_coverage.h"

#include <algorithm>

namespace engine {
namespace {

constexpr int kCoarseSamplesPerEdge = 6;
constexpr int kFineSamplesPerEdge = 16;
constexpr double kFineMargin = 0.04;  // intervals below the limit at which a face is sampled finely
constexpr double kSpurAim = 0.7;      // a spur ends this fraction of the limit short of its point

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
  std::size_t spurs = 0;
  for (const auto& entry : open) {
    ContourPoint u = entry.second;
    if (bins.any_within(u, limit, 1)) continue;  // covered by a spur added since
    redrop(u, probe);                            // the interpolated contact is an estimate: judge by the exact one
    const auto [r, seg] = bins.nearest(u, 4);
    if (r <= limit || seg == nullptr) continue;
    ContourRow& row = rows[seg->row];
    std::uint32_t anchor = seg->anchor;
    const std::uint32_t next = (anchor + 1) % static_cast<std::uint32_t>(row.points.size());
    if (!seg->spur && distance(u.cl, row.points[next].cl) < distance(u.cl, row.points[anchor].cl)) anchor = next;
    const ContourPoint& from = row.points[anchor];
    const double gap = distance(from.contact, u.contact) / u.interval_mm;
    if (gap > kSpurAim * limit) {
      const double t = 1 - kSpurAim * limit / gap;
      u = ContourPoint{from.cl + (u.cl - from.cl) * t, from.contact + (u.contact - from.contact) * t,
                       std::min(from.interval_mm, u.interval_mm), u.vertex};
      redrop(u, probe);
    }
    row.spurs[anchor].push_back(u);
    bins.add({from, u, seg->row, anchor, true});
    ++spurs;
  }
  return spurs;
}

}  // namespace engine
