#include "engine/plan/level_loops.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "common/parallel_for.h"

namespace engine {
namespace {

constexpr double kMergeMm = 1e-6;

Vec3 lerp(const Vec3& a, const Vec3& b, double t) { return a + (b - a) * t; }
Vec3 vec_of(const OpenMesh::Vec3d& p) { return {p[0], p[1], p[2]}; }

// Crossing points and the segments between them, for every level at once.
class LevelSlicer {
 public:
  LevelSlicer(const TriMesh& mesh, const std::vector<OffsetVertexData>& data, const std::vector<double>& field,
              double spacing, std::uint32_t max_level)
      : mesh_(mesh), data_(data), field_(field), spacing_(spacing), max_level_(max_level) {}

  /// True when some level crosses face f (what slice_face would add to); changes nothing.
  bool crossed(TriMesh::FaceHandle f) const {
    bool any = false;
    for_levels_of(f, [&](long, double) { any = true; });
    return any;
  }

  void slice_face(TriMesh::FaceHandle f) {
    for_levels_of(f, [&](long k, double c) {
      std::int64_t climb = -1, descend = -1;
      for (const auto h : mesh_.fh_range(f)) {
        const double from = field_[mesh_.from_vertex_handle(h).idx()], to = field_[mesh_.to_vertex_handle(h).idx()];
        if (from < c && to >= c) climb = crossing(h, static_cast<std::uint32_t>(k), c);
        if (from >= c && to < c) descend = crossing(h, static_cast<std::uint32_t>(k), c);
      }
      if (climb >= 0 && descend >= 0) next_[static_cast<std::size_t>(climb)] = descend;
    });
  }

  std::vector<LevelLoop> chain() const {
    std::vector<LevelLoop> loops;
    std::vector<char> seen(points_.size(), 0);
    for (std::size_t start = 0; start < points_.size(); ++start) {
      if (seen[start] || next_[start] < 0) continue;
      LevelLoop loop;
      loop.level = level_[start];
      std::int64_t p = static_cast<std::int64_t>(start);
      while (p >= 0 && !seen[static_cast<std::size_t>(p)]) {
        seen[static_cast<std::size_t>(p)] = 1;
        const LevelPoint& point = points_[static_cast<std::size_t>(p)];
        if (loop.points.empty() || (point.cl_mm - loop.points.back().cl_mm).norm() > kMergeMm)
          loop.points.push_back(point);
        p = next_[static_cast<std::size_t>(p)];
      }
      while (loop.points.size() > 1 && (loop.points.back().cl_mm - loop.points.front().cl_mm).norm() <= kMergeMm)
        loop.points.pop_back();
      if (loop.points.size() >= 3) loops.push_back(std::move(loop));
    }
    std::stable_sort(loops.begin(), loops.end(),
                     [](const LevelLoop& a, const LevelLoop& b) { return a.level < b.level; });
    return loops;
  }

 private:
  // visit(k, c) for the levels c = k spacing with lo < c <= hi over f's corners: some corner below (field < c),
  // some at or above.
  template <class Visit>
  void for_levels_of(TriMesh::FaceHandle f, Visit&& visit) const {
    double lo = INFINITY, hi = -INFINITY;
    for (const auto v : mesh_.fv_range(f)) {
      const double t = field_[v.idx()];
      if (!std::isfinite(t)) return;
      lo = std::min(lo, t), hi = std::max(hi, t);
    }
    for (long k = std::max(1L, static_cast<long>(std::floor(lo / spacing_)) + 1);
         static_cast<double>(k) * spacing_ <= hi && k <= static_cast<long>(max_level_); ++k) {
      const double c = static_cast<double>(k) * spacing_;
      if (lo < c) visit(k, c);
    }
  }

  // The point where level k (value c) crosses the edge of h, made once per (level, edge).
  std::int64_t crossing(TriMesh::HalfedgeHandle h, std::uint32_t k, double c) {
    const auto e = static_cast<std::uint64_t>(mesh_.edge_handle(h).idx());
    const std::uint64_t key = static_cast<std::uint64_t>(k) * mesh_.n_edges() + e;
    const auto [it, inserted] = index_.try_emplace(key, static_cast<std::int64_t>(points_.size()));
    if (!inserted) return it->second;
    auto below = mesh_.from_vertex_handle(h), above = mesh_.to_vertex_handle(h);
    if (field_[below.idx()] >= c) std::swap(below, above);
    const double tb = field_[below.idx()], ta = field_[above.idx()];
    const double t = (c - tb) / (ta - tb);
    const OffsetVertexData &db = data_[below.idx()], &da = data_[above.idx()];
    LevelPoint p;
    p.cl_mm = lerp(vec_of(mesh_.point(below)), vec_of(mesh_.point(above)), t);
    p.contact_mm = lerp(db.contact, da.contact, t);
    p.interval_mm = std::min(db.interval_mm, da.interval_mm);
    p.near_vertex = static_cast<std::uint32_t>(t < 0.5 ? below.idx() : above.idx());
    points_.push_back(p);
    level_.push_back(k);
    next_.push_back(-1);
    return it->second;
  }

  const TriMesh& mesh_;
  const std::vector<OffsetVertexData>& data_;
  const std::vector<double>& field_;
  double spacing_;
  std::uint32_t max_level_;
  std::unordered_map<std::uint64_t, std::int64_t> index_;
  std::vector<LevelPoint> points_;
  std::vector<std::uint32_t> level_;
  std::vector<std::int64_t> next_;
};

}  // namespace

std::vector<LevelLoop> extract_level_loops(const TriMesh& cl_mesh, const std::vector<OffsetVertexData>& data,
                                           const std::vector<double>& field, double spacing, std::uint32_t max_level) {
  if (!(spacing > 0)) return {};
  LevelSlicer slicer(cl_mesh, data, field, spacing, max_level);
  // Most faces lie off every level (a band's field is far outside it): those are found on every core, and
  // the faces a level crosses are sliced in order, so the points are numbered as one pass numbers them.
  std::vector<std::uint8_t> crossed(cl_mesh.n_faces(), 0);
  common::parallel_for(cl_mesh.n_faces(), [&](std::size_t f, unsigned) {
    crossed[f] = slicer.crossed(TriMesh::FaceHandle(static_cast<int>(f)));
  });
  for (const auto f : cl_mesh.faces())
    if (crossed[static_cast<std::size_t>(f.idx())]) slicer.slice_face(f);
  return slicer.chain();
}

}  // namespace engine
