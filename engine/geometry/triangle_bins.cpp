#include "engine/geometry/triangle_bins.h"

#include <algorithm>
#include <limits>
#include <numeric>

#include "common/error.h"
#include "common/parallel_for.h"

namespace engine {
namespace {

// Upper bound on bins, so a mesh with one huge triangle among tiny ones cannot exhaust memory.
constexpr double kMaxBins = 4.0e6;
constexpr double kNeedleSideRatio = 16;  // a box counts at least 1/16 of its long side

}  // namespace

TriangleBox box_of(Vec3 a, Vec3 b, Vec3 c) {
  return {std::min({a.x, b.x, c.x}), std::max({a.x, b.x, c.x}), std::min({a.y, b.y, c.y}),
          std::max({a.y, b.y, c.y}), std::min({a.z, b.z, c.z}), std::max({a.z, b.z, c.z})};
}

LargeBuffer<TriangleBox> boxes_of(std::span<const DropTriangle> triangles) {
  LargeBuffer<TriangleBox> boxes(triangles.size());
  common::parallel_for(
      triangles.size(),
      [&](std::size_t i, unsigned) { boxes[i] = box_of(triangles[i].v[0], triangles[i].v[1], triangles[i].v[2]); },
      4096);
  return boxes;
}

TriangleBins::TriangleBins(const std::vector<DropTriangle>& triangles, double query_radius_mm) {
  fill(boxes_of(triangles), query_radius_mm);
}

TriangleBins TriangleBins::of_boxes(std::span<const TriangleBox> triangles, double query_radius_mm) {
  TriangleBins bins;
  bins.fill(triangles, query_radius_mm);
  return bins;
}

void TriangleBins::fill(std::span<const TriangleBox> triangles, double query_radius_mm) {
  if (triangles.size() >= std::numeric_limits<std::uint32_t>::max())
    throw common::InputError("mesh has too many triangles for the drop-cutter index");
  constexpr double inf = std::numeric_limits<double>::infinity();
  bounds_min_mm_ = {inf, inf, inf};
  bounds_max_mm_ = {-inf, -inf, -inf};
  double extent_sum = 0;
  for (const TriangleBox& t : triangles) {
    bounds_min_mm_ = {std::min(bounds_min_mm_.x, t.x_min), std::min(bounds_min_mm_.y, t.y_min),
                      std::min(bounds_min_mm_.z, t.z_min)};
    bounds_max_mm_ = {std::max(bounds_max_mm_.x, t.x_max), std::max(bounds_max_mm_.y, t.y_max),
                      std::max(bounds_max_mm_.z, t.z_max)};
    // A needle (a CAD export's 25 x 0.06 mm facet) counts by its box's geometric mean side: by its long side,
    // a mesh of needles got bins holding thousands of them, and every drop and look-up read them all.
    const double dx = t.x_max - t.x_min, dy = t.y_max - t.y_min;
    extent_sum += std::max(std::sqrt(dx * dy), std::max(dx, dy) / kNeedleSideRatio);
  }
  if (triangles.empty()) return;

  // Bin size: a fifth of the query radius (a drop then visits at most 11 x 11 bins, most of them pruned by
  // their top), never below 1.5 typical triangle sizes (else a triangle is listed in many bins).
  const double width = bounds_max_mm_.x - bounds_min_mm_.x;
  const double height = bounds_max_mm_.y - bounds_min_mm_.y;
  const double mean_extent = extent_sum / static_cast<double>(triangles.size());
  double size = std::max({std::max(query_radius_mm, 0.0) / 5, 1.5 * mean_extent, 1e-9 * (width + height), 1e-12});
  size = std::max(size, std::sqrt(width * height / kMaxBins));
  bin_size_mm_ = size;
  bins_x_ = std::max(1, static_cast<int>(std::ceil(width / size)));
  bins_y_ = std::max(1, static_cast<int>(std::ceil(height / size)));

  // Counting pass, then fill (CSR), then sort each bin by falling top height. The two passes run on every core,
  // one range of bin rows a worker: each reads every box and files those in its rows, in index order, so each
  // bin lists its triangles as a serial pass would.
  const std::size_t bin_count = static_cast<std::size_t>(bins_x_) * static_cast<std::size_t>(bins_y_);
  const int ranges = static_cast<int>(std::min<std::size_t>(common::worker_slots(), bins_y_));
  const auto for_boxes_in_rows = [&](auto&& take) {
    common::parallel_for(
        static_cast<std::size_t>(ranges),
        [&](std::size_t r, unsigned) {
          const int lo = static_cast<int>(bins_y_ * r / ranges), hi = static_cast<int>(bins_y_ * (r + 1) / ranges);
          for (std::uint32_t index = 0; index < triangles.size(); ++index) {
            const BinRange b = cells_of(triangles[index]);
            for (int j = std::max(b.y0, lo); j <= std::min(b.y1, hi - 1); ++j)
              for (int i = b.x0; i <= b.x1; ++i) take(index, static_cast<std::size_t>(j) * bins_x_ + i);
          }
        },
        1);
  };
  LargeArray<std::uint64_t> counts(bin_count + 1, 0);
  for_boxes_in_rows([&](std::uint32_t, std::size_t bin) { ++counts[bin + 1]; });
  std::partial_sum(counts.begin(), counts.end(), counts.begin());
  if (counts[bin_count] >= std::numeric_limits<std::uint32_t>::max())
    throw common::InputError("drop-cutter index too large: the mesh's triangles overlap too many bins");
  starts_.assign(counts.begin(), counts.end());
  items_.resize(counts[bin_count]);
  LargeArray<std::uint32_t> fill(starts_.begin(), starts_.end() - 1);
  for_boxes_in_rows([&](std::uint32_t index, std::size_t bin) { items_[fill[bin]++] = index; });
  top_z_mm_.assign(bin_count, -inf);
  // Each bin sorted on its own, bins in parallel (the same result on any number of threads).
  common::parallel_for(bin_count, [&](std::size_t k, unsigned) {
    const auto first = items_.begin() + starts_[k], last = items_.begin() + starts_[k + 1];
    std::sort(first, last, [&](std::uint32_t a, std::uint32_t b) { return triangles[a].z_max > triangles[b].z_max; });
    if (first != last) top_z_mm_[k] = triangles[*first].z_max;
  });
}

BinRange TriangleBins::cells_of(const TriangleBox& box) const {
  return BinRange{cell_x(box.x_min), cell_x(box.x_max), cell_y(box.y_min), cell_y(box.y_max)};
}

int TriangleBins::cell_x(double x_mm) const {
  const double f = std::floor((x_mm - bounds_min_mm_.x) / bin_size_mm_);
  return static_cast<int>(std::clamp(f, 0.0, static_cast<double>(bins_x_ - 1)));
}

int TriangleBins::cell_y(double y_mm) const {
  const double f = std::floor((y_mm - bounds_min_mm_.y) / bin_size_mm_);
  return static_cast<int>(std::clamp(f, 0.0, static_cast<double>(bins_y_ - 1)));
}

std::span<const std::uint32_t> TriangleBins::candidates(double x_mm, double y_mm) const {
  if (bins_x_ == 0) return {};
  const double fx = std::floor((x_mm - bounds_min_mm_.x) / bin_size_mm_);
  const double fy = std::floor((y_mm - bounds_min_mm_.y) / bin_size_mm_);
  // The far edges belong to the last bin (a point on the mesh's max x is inside its box).
  const bool inside_x = fx >= 0 && (fx < bins_x_ || x_mm <= bounds_max_mm_.x);
  const bool inside_y = fy >= 0 && (fy < bins_y_ || y_mm <= bounds_max_mm_.y);
  if (!(inside_x && inside_y)) return {};  // also rejects NaN
  const std::size_t k = static_cast<std::size_t>(cell_y(y_mm)) * bins_x_ + static_cast<std::size_t>(cell_x(x_mm));
  return {items_.data() + starts_[k], items_.data() + starts_[k + 1]};
}

}  // namespace engine
