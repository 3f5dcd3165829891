#include "engine/geometry/triangle_bins.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/error.h"

namespace engine {
namespace {

// Upper bound on bins, so a mesh with one huge triangle among tiny ones cannot exhaust memory.
constexpr double kMaxBins = 4.0e6;

struct BinRange {
  int x0, x1, y0, y1;
};

}  // namespace

TriangleBins::TriangleBins(const std::vector<DropTriangle>& triangles, double reach_mm) {
  if (triangles.size() >= std::numeric_limits<std::uint32_t>::max())
    throw common::InputError("mesh has too many triangles for the drop-cutter index");
  constexpr double inf = std::numeric_limits<double>::infinity();
  bounds_min_mm_ = {inf, inf, inf};
  bounds_max_mm_ = {-inf, -inf, -inf};
  double extent_sum = 0;
  for (const DropTriangle& t : triangles) {
    for (const Vec3& v : t.v) {
      bounds_min_mm_ = {std::min(bounds_min_mm_.x, v.x), std::min(bounds_min_mm_.y, v.y),
                        std::min(bounds_min_mm_.z, v.z)};
      bounds_max_mm_ = {std::max(bounds_max_mm_.x, v.x), std::max(bounds_max_mm_.y, v.y),
                        std::max(bounds_max_mm_.z, v.z)};
    }
    extent_sum += std::max(t.x_max - t.x_min, t.y_max - t.y_min);
  }
  if (triangles.empty()) return;

  // Bin size: about half the reach (a query's candidates are then mostly real neighbours), never below
  // the typical triangle extent (else each triangle is listed in too many bins), and few enough bins.
  const double reach = std::max(reach_mm, 0.0);
  origin_x_ = bounds_min_mm_.x - reach;
  origin_y_ = bounds_min_mm_.y - reach;
  const double width = bounds_max_mm_.x - bounds_min_mm_.x + 2 * reach;
  const double height = bounds_max_mm_.y - bounds_min_mm_.y + 2 * reach;
  const double mean_extent = extent_sum / static_cast<double>(triangles.size());
  double size = std::max({reach / 2, mean_extent, 1e-9 * (width + height)});
  size = std::max(size, std::sqrt(width * height / kMaxBins));
  bin_size_mm_ = size;
  bins_x_ = std::max(1, static_cast<int>(std::ceil(width / size)));
  bins_y_ = std::max(1, static_cast<int>(std::ceil(height / size)));

  auto range_of = [&](const DropTriangle& t) {
    auto cell = [&](double v, double origin, int count) {
      return std::clamp(static_cast<int>(std::floor((v - origin) / size)), 0, count - 1);
    };
    return BinRange{cell(t.x_min - reach, origin_x_, bins_x_), cell(t.x_max + reach, origin_x_, bins_x_),
                    cell(t.y_min - reach, origin_y_, bins_y_), cell(t.y_max + reach, origin_y_, bins_y_)};
  };

  // Counting pass, then fill (CSR), then sort each bin by falling top height.
  const std::size_t bin_count = static_cast<std::size_t>(bins_x_) * static_cast<std::size_t>(bins_y_);
  std::vector<std::uint64_t> counts(bin_count + 1, 0);
  for (const DropTriangle& t : triangles) {
    const BinRange b = range_of(t);
    for (int j = b.y0; j <= b.y1; ++j)
      for (int i = b.x0; i <= b.x1; ++i) ++counts[static_cast<std::size_t>(j) * bins_x_ + i + 1];
  }
  for (std::size_t k = 1; k <= bin_count; ++k) counts[k] += counts[k - 1];
  if (counts[bin_count] >= std::numeric_limits<std::uint32_t>::max())
    throw common::InputError("drop-cutter index too large: the radius is huge against the mesh's triangles");
  starts_.assign(counts.begin(), counts.end());
  items_.resize(counts[bin_count]);
  std::vector<std::uint32_t> fill(starts_.begin(), starts_.end() - 1);
  for (std::uint32_t index = 0; index < triangles.size(); ++index) {
    const BinRange b = range_of(triangles[index]);
    for (int j = b.y0; j <= b.y1; ++j)
      for (int i = b.x0; i <= b.x1; ++i) items_[fill[static_cast<std::size_t>(j) * bins_x_ + i]++] = index;
  }
  for (std::size_t k = 0; k < bin_count; ++k) {
    std::sort(items_.begin() + starts_[k], items_.begin() + starts_[k + 1],
              [&](std::uint32_t a, std::uint32_t b) { return triangles[a].z_max > triangles[b].z_max; });
  }
}

std::span<const std::uint32_t> TriangleBins::candidates(double x_mm, double y_mm) const {
  if (bins_x_ == 0) return {};
  const double fx = std::floor((x_mm - origin_x_) / bin_size_mm_);
  const double fy = std::floor((y_mm - origin_y_) / bin_size_mm_);
  if (!(fx >= 0 && fy >= 0 && fx < bins_x_ && fy < bins_y_)) return {};  // also rejects NaN
  const std::size_t k = static_cast<std::size_t>(fy) * bins_x_ + static_cast<std::size_t>(fx);
  return {items_.data() + starts_[k], items_.data() + starts_[k + 1]};
}

}  // namespace engine
