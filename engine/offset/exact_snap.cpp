#include "engine/offset/exact_snap.h"

#include <algorithm>
#include <thread>

namespace engine {

namespace {

OpenMesh::Vec3d to_om(Vec3 v) { return {v.x, v.y, v.z}; }

struct Partial {
  SnapStats stats;
};

void snap_range(TriangleList& list, const CutterLocator& locator, const std::vector<std::uint8_t>* only,
                bool floor, std::size_t begin, std::size_t end, Partial* out) {
  for (std::size_t v = begin; v < end; ++v) {
    if (only != nullptr && (*only)[v] == 0) continue;
    const OpenMesh::Vec3d old_cl = list.cl_points[v];
    // The ball at vertex + r n touches the vertex; with n pointing up that point is on its lower half, so the
    // ball cannot sit lower there without penetrating it.
    const bool use_floor = floor && old_cl[2] > list.contacts[v][2];
    const auto location = use_floor ? locator.locate_above(old_cl[0], old_cl[1], old_cl[2] - 1e-6)
                                    : locator.locate(old_cl[0], old_cl[1]);
    if (!location) {
      ++out->stats.unreachable;
      continue;
    }
    list.cl_points[v] = to_om(location->cl_point);
    list.contacts[v] = to_om(location->contact);
    out->stats.max_move_mm = std::max(out->stats.max_move_mm, (list.cl_points[v] - old_cl).norm());
    ++out->stats.snapped;
  }
}

}  // namespace

SnapStats snap_to_exact(TriangleList& list, const CutterLocator& locator, std::vector<std::uint8_t>* only,
                        bool paper_offset_floor) {
  const std::size_t n = list.vertex_count();
  const unsigned threads = std::clamp(std::thread::hardware_concurrency(), 1u, 2u);
  std::vector<Partial> partial(threads);
  std::vector<std::thread> workers;
  const std::size_t chunk = (n + threads - 1) / threads;
  for (unsigned t = 0; t < threads; ++t) {
    const std::size_t begin = std::min(n, t * chunk), end = std::min(n, begin + chunk);
    workers.emplace_back(snap_range, std::ref(list), std::cref(locator), only, paper_offset_floor, begin, end,
                         &partial[t]);
  }
  for (auto& worker : workers) worker.join();
  SnapStats total;
  for (const auto& p : partial) {
    total.snapped += p.stats.snapped;
    total.unreachable += p.stats.unreachable;
    total.max_move_mm = std::max(total.max_move_mm, p.stats.max_move_mm);
  }
  if (only != nullptr) std::fill(only->begin(), only->end(), 0);
  return total;
}

SnapStats resample(TriangleList& list, const GuidedSampler& sampler, const std::vector<std::uint8_t>* only) {
  const std::size_t n = list.vertex_count();
  std::vector<std::optional<SurfaceSample>> samples(n);
  auto work = [&](std::size_t first, std::size_t stride) {
    for (std::size_t v = first; v < n; v += stride) {
      if (only == nullptr || (*only)[v] != 0) samples[v] = sampler(list.cl_points[v][0], list.cl_points[v][1], list.cl_points[v][2]);
    }
  };
  std::thread helper(work, 1, 2);
  work(0, 2);
  helper.join();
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
