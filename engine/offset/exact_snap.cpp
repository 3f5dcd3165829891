#include "engine/offset/exact_snap.h"

#include <algorithm>

#include "common/parallel_for.h"

namespace engine {

namespace {

OpenMesh::Vec3d to_om(Vec3 v) { return {v.x, v.y, v.z}; }

// Snaps vertex v (if `only` selects it) into `stats`, the calling worker's own.
void snap_vertex(TriangleList& list, const CutterLocator& locator, const std::vector<std::uint8_t>* only, bool floor,
                 std::size_t v, SnapStats& stats) {
  if (only != nullptr && (*only)[v] == 0) return;
  const OpenMesh::Vec3d old_cl = list.cl_points[v];
  // The ball at vertex + r n touches the vertex; with n pointing up that point is on its lower half, so the
  // ball cannot sit lower there without penetrating it.
  const bool use_floor = floor && old_cl[2] > list.contacts[v][2];
  const auto location =
      use_floor ? locator.locate_above(old_cl[0], old_cl[1], old_cl[2] - 1e-6) : locator.locate(old_cl[0], old_cl[1]);
  if (!location) {
    ++stats.unreachable;
    return;
  }
  list.cl_points[v] = to_om(location->cl_point);
  list.contacts[v] = to_om(location->contact);
  stats.max_move_mm = std::max(stats.max_move_mm, (list.cl_points[v] - old_cl).norm());
  ++stats.snapped;
}

}  // namespace

SnapStats snap_to_exact(TriangleList& list, const CutterLocator& locator, std::vector<std::uint8_t>* only,
                        bool paper_offset_floor) {
  std::vector<SnapStats> partial(common::worker_slots());
  common::parallel_for(list.vertex_count(), [&](std::size_t v, unsigned worker) {
    snap_vertex(list, locator, only, paper_offset_floor, v, partial[worker]);
  });
  SnapStats total;
  for (const auto& p : partial) {
    total.snapped += p.snapped;
    total.unreachable += p.unreachable;
    total.max_move_mm = std::max(total.max_move_mm, p.max_move_mm);
  }
  if (only != nullptr) std::fill(only->begin(), only->end(), 0);
  return total;
}

SnapStats resample(TriangleList& list, const GuidedSampler& sampler, const std::vector<std::uint8_t>* only) {
  const std::size_t n = list.vertex_count();
  std::vector<std::optional<SurfaceSample>> samples(n);
  common::parallel_for(n, [&](std::size_t v, unsigned) {
    if (only == nullptr || (*only)[v] != 0)
      samples[v] = sampler(list.cl_points[v][0], list.cl_points[v][1], list.cl_points[v][2]);
  });
  SnapStats stats;
  for (std::size_t v = 0; v < n; ++v) {
    if (only != nullptr && (*only)[v] == 0) continue;
    if (!samples[v]) {
      ++stats.unreachable;
      continue;
    }
    const SurfaceSample& s = *samples[v];
    stats.max_move_mm = std::max(stats.max_move_mm, (s.cl_point - list.cl_points[v]).norm());
    list.cl_points[v] = s.cl_point;
    list.contacts[v] = s.contact;
    list.interval_mm[v] = s.interval_mm;
    list.curvature_radius_mm[v] = s.curvature_radius_mm;
    list.concave_unreachable[v] = s.concave_unreachable ? 1 : 0;
    ++stats.snapped;
  }
  return stats;
}

}  // namespace engine
