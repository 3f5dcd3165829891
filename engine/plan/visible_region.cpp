#include "engine/plan/visible_region.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <vector>

#include "common/parallel_for.h"
#include "engine/core/large_array.h"
#include "engine/mesh/mesh_assembly.h"

namespace engine {
namespace {

using P = OpenMesh::Vec3d;

// Height of the triangle (a, b, c) above (x, y) if (x, y) is inside its XY projection.
bool height_at(const P& a, const P& b, const P& c, double x, double y, double& z) {
  const double d = (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]);
  if (std::abs(d) < 1e-14) return false;
  const double u = ((x - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (y - a[1])) / d;
  const double v = ((b[0] - a[0]) * (y - a[1]) - (x - a[0]) * (b[1] - a[1])) / d;
  if (u < -1e-12 || v < -1e-12 || u + v > 1 + 1e-12) return false;
  z = a[2] + u * (b[2] - a[2]) + v * (c[2] - a[2]);
  return true;
}

}  // namespace

VisibleRegion extract_visible_from_top(const TriMesh& design_mesh, double min_normal_z) {
  const std::size_t nf = design_mesh.n_faces();
  LargeBuffer<std::array<P, 3>> tri(nf);  // a face that is not a live triangle: three points at the origin
  // The corners on every core, with each worker's box (a minimum and maximum do not depend on the split).
  struct alignas(64) Box {  // a cache line each: workers updating neighbouring boxes would share one
    P lo{1e300, 1e300, 0}, hi{-1e300, -1e300, 0};
  };
  std::vector<Box> worker_box(common::worker_slots());
  common::parallel_for(nf, [&](std::size_t f, unsigned worker) {
    int corner[3];
    if (!triangle_corners(design_mesh, TriMesh::FaceHandle(static_cast<int>(f)), corner)) {
      tri[f] = {P(0, 0, 0), P(0, 0, 0), P(0, 0, 0)};
      return;
    }
    for (int k = 0; k < 3; ++k) tri[f][k] = design_mesh.point(TriMesh::VertexHandle(corner[k]));
    for (const P& p : tri[f]) worker_box[worker].lo.minimize(p), worker_box[worker].hi.maximize(p);
  });
  P lo(1e300, 1e300, 0), hi(-1e300, -1e300, 0);
  for (const Box& box : worker_box) lo.minimize(box.lo), hi.maximize(box.hi);
  // XY bins about as many as faces; each face listed in every bin its bounding box touches (CSR layout: a
  // counting pass, then the fill; one vector per bin was a million allocations on a million faces).
  const int bins = std::max(1, static_cast<int>(std::sqrt(static_cast<double>(nf))));
  const double bw = std::max((hi[0] - lo[0]) / bins, 1e-9), bh = std::max((hi[1] - lo[1]) / bins, 1e-9);
  auto bin_x = [&](double x) { return std::clamp(static_cast<int>((x - lo[0]) / bw), 0, bins - 1); };
  auto bin_y = [&](double y) { return std::clamp(static_cast<int>((y - lo[1]) / bh), 0, bins - 1); };
  struct Range {
    int x0, x1, y0, y1;
  };
  auto range_of = [&](const std::array<P, 3>& t) {
    return Range{bin_x(std::min({t[0][0], t[1][0], t[2][0]})), bin_x(std::max({t[0][0], t[1][0], t[2][0]})),
                 bin_y(std::min({t[0][1], t[1][1], t[2][1]})), bin_y(std::max({t[0][1], t[1][1], t[2][1]}))};
  };
  // Both passes on every core, each slot taken by an atomic increment: the order of a bin's faces then depends
  // on the split, but a face's visibility does not (no face of its bin lies above it, in any order).
  const std::size_t bin_count = static_cast<std::size_t>(bins) * bins;
  LargeArray<std::uint64_t> start(bin_count + 1, 0);
  const auto for_each_bin = [&](std::size_t f, auto&& take) {
    const Range r = range_of(tri[f]);
    for (int j = r.y0; j <= r.y1; ++j)
      for (int i = r.x0; i <= r.x1; ++i) take(static_cast<std::size_t>(j) * bins + i);
  };
  common::parallel_for(nf, [&](std::size_t f, unsigned) {
    for_each_bin(f, [&](std::size_t k) { std::atomic_ref(start[k + 1]).fetch_add(1, std::memory_order_relaxed); });
  });
  for (std::size_t k = 1; k <= bin_count; ++k) start[k] += start[k - 1];
  LargeBuffer<std::uint32_t> items(start[bin_count]);
  {
    LargeArray<std::uint64_t> fill(start.begin(), start.end() - 1);
    common::parallel_for(nf, [&](std::size_t f, unsigned) {
      for_each_bin(f, [&](std::size_t k) {
        items[std::atomic_ref(fill[k]).fetch_add(1, std::memory_order_relaxed)] = static_cast<std::uint32_t>(f);
      });
    });
  }
  // The ray tests are independent per face, run in parallel; areas are summed afterwards in face order, so
  // the totals do not depend on the split.
  LargeBuffer<double> area(nf);
  std::vector<char> keep(nf, 0);
  common::parallel_for(nf, [&](std::size_t f, unsigned) {
    const auto& t = tri[f];
    const P n = (t[1] - t[0]) % (t[2] - t[0]);
    area[f] = 0.5 * n.norm();
    bool visible = area[f] > 0 && n[2] / (2 * area[f]) > min_normal_z;
    const P c = (t[0] + t[1] + t[2]) / 3.0;
    const double eps = 1e-7 * (1 + std::abs(c[2]));
    const std::size_t k = static_cast<std::size_t>(bin_y(c[1])) * bins + bin_x(c[0]);
    for (std::uint64_t it = start[k]; visible && it < start[k + 1]; ++it) {
      const std::uint32_t g = items[it];
      double z = 0;
      if (g != f && height_at(tri[g][0], tri[g][1], tri[g][2], c[0], c[1], z) && z > c[2] + eps) visible = false;
    }
    keep[f] = visible;
  });
  VisibleRegion out;
  for (std::size_t f = 0; f < nf; ++f) {
    out.area_in_mm2 += area[f];
    if (!keep[f]) out.area_left_out_mm2 += area[f], ++out.faces_left_out;
  }
  std::size_t used_vertices = 0;
  for (const auto vh : design_mesh.vertices()) used_vertices += design_mesh.is_isolated(vh) ? 0 : 1;
  if (out.faces_left_out == 0 && used_vertices == design_mesh.n_vertices()) {
    out.whole = true;
    release_cached_large_buffers();
    return out;
  }
  out.mesh.reserve(design_mesh.n_vertices(), design_mesh.n_edges(), nf - out.faces_left_out);
  std::vector<TriMesh::VertexHandle> map(design_mesh.n_vertices());
  for (const auto fh : design_mesh.faces()) {
    if (!keep[fh.idx()]) continue;
    std::array<TriMesh::VertexHandle, 3> v;
    int k = 0;
    for (const auto vh : design_mesh.fv_range(fh)) {
      if (!map[vh.idx()].is_valid()) map[vh.idx()] = out.mesh.add_vertex(design_mesh.point(vh));
      v[k++] = map[vh.idx()];
    }
    out.mesh.add_face(v[0], v[1], v[2]);
  }
  update_normals(out.mesh);
  release_cached_large_buffers();
  return out;
}

}  // namespace engine
