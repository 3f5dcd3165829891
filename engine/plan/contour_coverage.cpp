#include "engine/plan/contour_coverage.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/parallel_for.h"

namespace engine {
namespace {

constexpr int kCoarseSamplesPerEdge = 6;       // on an edge half an interval long or longer; shorter edges get
constexpr int kFineSamplesPerEdge = 16;        // fewer, as far apart (a finely refined face needs no more)
constexpr double kFineShare = 0.8;             // of the allowance: a face with a coarse sample left more is
                                               // sampled finely
constexpr double kSpurAim = 0.7;               // a spur ends this fraction of the limit short of its point
constexpr double kAnchorSlackIntervals = 0.3;  // row points this much farther than the nearest may start a spur
constexpr double kSpurStepIntervals = 0.9;     // the longest step of a spur

constexpr double kLeastNormalZ = 0.2;  // steeper corners are taken as this steep (the slack's bound)

struct FaceCorners {
  ContourPoint corner[3];
  double interval_mm = 0;  // the smallest of the three
};

// How far, vertically, the design may lie from the chord of the face's contacts: the smooth surface's departure
// from it, (n_j - n_i).(c_j - c_i) / 8 over the edges, from the corner normals n = (CL - contact) / r (exact),
// and the design facets' own sag bound; over steep corners taken as kLeastNormalZ. The facets' part is at most
// the smooth part again (over cos(theta / 2)): between its two tangent planes a surface departs from a chord of
// length d whose normals turn by theta at most d tan(theta / 2) / 2, about twice the arc's d theta / 8, however
// long its facets (a needle mesh's 25 mm facets made the k e^2 / 8 bound 20 mm, and every sample a look-up).
double chord_slack_mm(const FaceCorners& f, double radius_mm, double facet_sag_mm) {
  Vec3 n[3];
  double least_z = 1;
  for (int k = 0; k < 3; ++k) {
    n[k] = (f.corner[k].cl - f.corner[k].contact) * (1 / radius_mm);
    least_z = std::min(least_z, n[k].z);
  }
  double smooth = 0, least_cos_half = 1;
  for (int k = 0; k < 3; ++k) {
    const int j = (k + 1) % 3;
    smooth = std::max(smooth, std::abs((n[j] - n[k]).dot(f.corner[j].contact - f.corner[k].contact)) / 8);
    least_cos_half = std::min(least_cos_half, std::sqrt(std::max(0.0, (1 + n[j].dot(n[k])) / 2)));
  }
  // smooth ~ d sin(theta / 2) / 4: over cos(theta / 2) it is the tangent planes' d tan(theta / 2) / 4.
  const double kinked = smooth / std::max(kLeastNormalZ, least_cos_half);
  return (smooth + std::min(kinked, facet_sag_mm)) / std::max(kLeastNormalZ, least_z);
}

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

// The end of a spur from `from` towards `u`: kSpurAim x limit short of u, or u itself when nearer; on the
// design (re-dropped), as the coverage it gives is judged from the ball there.
ContourPoint spur_tip(const ContourPoint& from, const ContourPoint& u, double limit, const TipProbe& probe) {
  const double gap = distance(from.contact, u.contact) / u.interval_mm;
  if (!(gap > kSpurAim * limit)) return u;
  const double t = 1 - kSpurAim * limit / gap;
  ContourPoint tip{from.cl + (u.cl - from.cl) * t, from.contact + (u.contact - from.contact) * t,
                   std::min(from.interval_mm, u.interval_mm), u.vertex};
  redrop(tip, probe);
  return tip;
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
  add_loop_steps(bins, rows);
  return bins;
}

std::vector<std::pair<double, ContourPoint>> uncovered_points(const RefinedOffset& refined, const CutStepBins& bins,
                                                              const CoverageLimits& limits, const TipProbe& probe,
                                                              std::size_t* unreachable) {
  const TriMesh& mesh = refined.offset_mesh;
  const double r = limits.radius_mm;
  // The interpolated contact lies on the chord of the contacts; the design's own height there is the point.
  const auto on_design = [&](ContourPoint p) {
    if (const auto z = probe.surface_z_mm(p.contact.x, p.contact.y)) p.contact.z = *z;
    return p;
  };
  // A facet of edge e under curvature k sags at most k e^2 / 8; k at most the sharpest convex curvature of
  // the vertices, or 1 / r (a hollow any tighter is refused).
  double curvature = 1 / r;
  for (const OffsetVertexData& d : refined.vertex_data)
    if (std::isfinite(d.curvature_radius_mm) && d.curvature_radius_mm != 0)
      curvature = std::max(curvature, 1 / std::abs(d.curvature_radius_mm));
  const double facet_sag_mm = curvature * std::pow(probe.longest_facet_edge_mm(), 2) / 8;
  const double coarse_mm = kFineShare * limits.allowed_mm;
  // Each found sample keeps its face and its place among that face's samples: the order the plan takes them
  // in (most material first, then face order) is then the same however the faces were shared out.
  struct Found {
    double material_mm;
    ContourPoint point;
    std::size_t face;
    std::uint32_t sample;
  };
  std::vector<std::vector<Found>> found(common::worker_slots());
  std::vector<std::size_t> unreachable_of(common::worker_slots(), 0);
  // A point that a ball standing at its own CL point leaves over the allowance lies where the ball cannot
  // reach (a hollow narrower than the ball): no spur brings it closer; it is counted, not spurred. A ball
  // standing at one of the face's corners (exact CL points) that leaves it within the allowance shows it
  // reachable without a drop: on a smooth part that answers nearly every open point.
  const auto unreachable_at = [&](const ContourPoint& p, const FaceCorners& corners) {
    for (const ContourPoint& c : corners.corner)
      if (residue_mm(p.contact, c, c, r) <= limits.allowed_mm) return false;
    ContourPoint aim = p;
    redrop(aim, probe);
    return residue_mm(p.contact, aim, aim, r) > limits.allowed_mm;
  };
  common::parallel_for(mesh.n_faces(), [&](std::size_t face, unsigned worker) {
    int corner[3];
    if (!triangle_corners(mesh, TriMesh::FaceHandle(static_cast<int>(face)), corner)) return;
    FaceCorners corners;
    for (int k = 0; k < 3; ++k) corners.corner[k] = vertex_point(refined, TriMesh::VertexHandle(corner[k]));
    corners.interval_mm =
        std::min({corners.corner[0].interval_mm, corners.corner[1].interval_mm, corners.corner[2].interval_mm});
    // Coarse: material is 1-Lipschitz in the point, so a chord point left at most the threshold less the
    // slack needs no look-up of the design.
    const double sure_mm = coarse_mm - chord_slack_mm(corners, r, facet_sag_mm);
    // The step that covered the face's last sample usually covers the next: asked first.
    const CutStepBins::Step* hint = nullptr;
    const auto covered = [&](const ContourPoint& p, double allowed_mm) {
      if (hint && residue_mm(p.contact, hint->a, hint->b, r) <= allowed_mm) return true;
      const CutStepBins::Step* s = bins.first_leaving_at_most(p, r, allowed_mm, 1);
      if (s) hint = s;
      return s != nullptr;
    };
    // A face across which the contact jumps (its contacts spread more than kContactJumpRatio x its CL
    // points: the CL surface bridging a hollow narrower than the ball) holds no point the ball touches; the
    // design under it is the hollow's, counted as out of reach, not sampled.
    double contact_span = 0, cl_span = 0;
    for (int k = 0; k < 3; ++k) {
      const ContourPoint& a = corners.corner[k];
      const ContourPoint& b = corners.corner[(k + 1) % 3];
      contact_span = std::max(contact_span, distance(a.contact, b.contact));
      cl_span = std::max(cl_span, distance(a.cl, b.cl));
    }
    const auto samples_per_edge = [&](int per_interval) {
      const double span = std::max(contact_span, cl_span) / corners.interval_mm;
      return std::clamp(static_cast<int>(std::ceil(2 * per_interval * span)), 1, per_interval);
    };
    const int coarse_n = samples_per_edge(kCoarseSamplesPerEdge), fine_n = samples_per_edge(kFineSamplesPerEdge);
    if (contact_span > kContactJumpRatio * cl_span) {
      unreachable_of[worker] += static_cast<std::size_t>((coarse_n + 1) * (coarse_n + 2) / 2);
      return;
    }
    // A coarse sample left near the allowance sends the face to the fine pass, unless the ball cannot reach
    // it at all (then it is only counted).
    bool near_limit = false;
    for_face_samples(corners, coarse_n, [&](const ContourPoint& sample) {
      if (covered(sample, sure_mm)) return true;
      const ContourPoint p = on_design(sample);
      if (covered(p, coarse_mm)) return true;
      if (unreachable_at(p, corners)) {
        ++unreachable_of[worker];
        return true;
      }
      near_limit = true;
      return false;
    });
    if (!near_limit) return;
    const double sure_fine_mm = limits.allowed_mm - (coarse_mm - sure_mm);
    std::uint32_t sample_index = 0;
    for_face_samples(corners, fine_n, [&](const ContourPoint& sample) {
      ++sample_index;
      if (covered(sample, sure_fine_mm)) return true;
      const ContourPoint p = on_design(sample);
      if (covered(p, limits.allowed_mm)) return true;
      if (unreachable_at(p, corners)) {  // counted, not spurred (see unreachable_at)
        ++unreachable_of[worker];
        return true;
      }
      found[worker].push_back({bins.least_residue_mm(p, r, 4), p, face, sample_index});
      return true;
    });
  });
  std::vector<Found> all;
  for (auto& part : found) all.insert(all.end(), part.begin(), part.end());
  if (unreachable) {
    *unreachable = 0;
    for (const std::size_t n : unreachable_of) *unreachable += n;
  }
  std::sort(all.begin(), all.end(), [](const Found& a, const Found& b) {
    if (a.material_mm != b.material_mm) return a.material_mm > b.material_mm;
    return a.face != b.face ? a.face < b.face : a.sample < b.sample;
  });
  std::vector<std::pair<double, ContourPoint>> open;
  open.reserve(all.size());
  for (const Found& f : all) open.push_back({f.material_mm, f.point});
  return open;
}

std::size_t add_coverage_spurs(std::vector<ContourRow>& rows, CutStepBins& bins,
                               const std::vector<std::pair<double, ContourPoint>>& open, const CoverageLimits& limits,
                               const TipProbe& probe) {
  const double r = limits.radius_mm, allowed = limits.allowed_mm, limit = limits.spur_limit;
  XyCellIndex nearby(bins.cell_mm());  // the open points, to find those around a spur
  for (std::size_t q = 0; q < open.size(); ++q) {
    const Vec3& at = open[q].second.cl;
    nearby.add(static_cast<std::uint32_t>(q), at.x, at.x, at.y, at.y);
  }
  const auto leaves = [&](const ContourPoint& p, const ContourPoint& from, const ContourPoint& tip) {
    return residue_mm(p.contact, from, tip, r) <= allowed;
  };
  std::vector<char> covered(open.size(), 0);
  for (std::size_t k = 0; k < open.size(); ++k) {
    if (covered[k]) continue;
    const ContourPoint& u = open[k].second;
    if (bins.any_leaving_at_most(u, r, allowed, 1)) continue;  // covered by a spur added since
    // Where the ball touches when its centre stands at u's CL point (x, y): the spur's aim; and how far the
    // nearest row point is from it (spurs cannot start a spur).
    ContourPoint aim = u;
    redrop(aim, probe);
    double nearest_row = std::numeric_limits<double>::infinity();
    bins.for_each_near(aim, 4, [&](const CutStepBins::Step& s) {
      if (!s.spur) nearest_row = std::min(nearest_row, distance(s.a.contact, aim.contact) / aim.interval_mm);
      return true;
    });
    if (!std::isfinite(nearest_row)) continue;
    // The open points around u, and of the row points near it the one whose spur covers most of them (the
    // corner of the inner level, for a corner gap), then the shortest.
    std::vector<std::size_t> around;
    nearby.for_each_near(u.cl.x, u.cl.y, 1, [&](std::uint32_t q) {
      if (!covered[q]) around.push_back(q);
      return true;
    });
    // Each candidate's tip (a drop) and what it covers are worked out on every core; the choice then goes
    // through them in the order the bins list them, as one loop would.
    std::vector<SpurChoice> candidates;
    std::vector<const ContourPoint*> anchors;
    bins.for_each_near(aim, 4, [&](const CutStepBins::Step& s) {
      if (s.spur) return true;
      if (distance(s.a.contact, aim.contact) / aim.interval_mm > nearest_row + kAnchorSlackIntervals) return true;
      candidates.push_back({s.row, s.anchor, s.a, 0, std::numeric_limits<double>::infinity()});
      anchors.push_back(&s.a);
      return true;
    });
    common::parallel_for(
        candidates.size(),
        [&](std::size_t c, unsigned) {
          const ContourPoint& from = *anchors[c];
          ContourPoint tip = spur_tip(from, aim, limit, probe);
          if (!leaves(u, from, tip)) tip = aim;  // short of it the spur leaves u uncut: all the way
          std::size_t covers = 0;
          for (const std::size_t q : around) covers += leaves(open[q].second, from, tip);
          candidates[c].tip = tip;
          candidates[c].covers = covers;
          candidates[c].length = distance(from.cl, tip.cl);
        },
        1);
    SpurChoice best;
    for (const SpurChoice& c : candidates)
      if (c.covers > best.covers || (c.covers == best.covers && c.length < best.length)) best = c;
    if (!std::isfinite(best.length)) continue;
    // The spur as it will be cut: split into steps under 0.9 of an interval, and where its chord would sag
    // (the gouge guard lifts a convex chord onto the surface), each piece re-dropped. Where that leaves u
    // uncut, it goes all the way to the aim.
    ContourRow& row = rows[best.row];
    const ContourPoint from = row.points[best.anchor];
    const auto path_to = [&](const ContourPoint& tip) {
      SpurPath path;
      append_split(path, from, tip, r, limits.chord_sag_mm, kSpurStepIntervals, probe);
      path.push_back(tip);
      return path;
    };
    const auto path_leaves = [&](const ContourPoint& p, const SpurPath& path) {
      for (std::size_t j = 0; j < path.size(); ++j)
        if (leaves(p, j == 0 ? from : path[j - 1], path[j])) return true;
      return false;
    };
    SpurPath path = path_to(best.tip);
    if (!path_leaves(u, path) && (path.back().cl.x != aim.cl.x || path.back().cl.y != aim.cl.y)) path = path_to(aim);
    for (std::size_t j = 0; j < path.size(); ++j)
      bins.add({j == 0 ? from : path[j - 1], path[j], best.row, best.anchor, true});
    for (const std::size_t q : around)
      if (path_leaves(open[q].second, path)) covered[q] = 1;
    row.spurs[best.anchor].push_back(std::move(path));
  }
  // What the spurs left, counted on every core (a count: any split).
  struct alignas(64) Left {
    std::size_t count = 0;
  };
  std::vector<Left> left(common::worker_slots());
  common::parallel_for(open.size(), [&](std::size_t q, unsigned worker) {
    left[worker].count += !bins.any_leaving_at_most(open[q].second, r, allowed, 4);
  });
  std::size_t total = 0;
  for (const Left& l : left) total += l.count;
  return total;
}

}  // namespace engine
