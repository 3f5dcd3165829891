#pragma once
// TriangleBins: a uniform XY grid over a set of triangles. Each bin lists the triangles whose XY box,
// grown by a reach (the ball radius), overlaps the bin, sorted by falling top height, so a query at (x, y)
// reads one bin and can stop at the first triangle too low to matter. Built once, then read-only.
//
//   +----+----+----+      bin size ~ max(reach / 2, typical triangle size), capped so the total number of
//   |    | ## |    |      references stays a small multiple of the triangle count.
//   +----+----+----+      ## = bins a triangle (grown by reach) is listed in
#include <cstdint>
#include <span>
#include <vector>

#include "engine/geometry/drop_triangle.h"

namespace engine {

class TriangleBins {
 public:
  TriangleBins() = default;
  /// Bins `triangles` (by index) with their XY boxes grown by `reach_mm` (>= 0).
  TriangleBins(const std::vector<DropTriangle>& triangles, double reach_mm);

  /// Indices of the triangles that may lie within reach of (x, y), highest z_max first; empty outside.
  std::span<const std::uint32_t> candidates(double x_mm, double y_mm) const;

  Vec3 bounds_min_mm() const { return bounds_min_mm_; }  // of the triangles' corners
  Vec3 bounds_max_mm() const { return bounds_max_mm_; }
  int bins_x() const { return bins_x_; }
  int bins_y() const { return bins_y_; }
  std::size_t references() const { return items_.size(); }  // total triangle entries over all bins

 private:
  Vec3 bounds_min_mm_, bounds_max_mm_;
  double origin_x_ = 0, origin_y_ = 0;  // lower-left corner of bin (0, 0): bounds grown by reach
  double bin_size_mm_ = 1;
  int bins_x_ = 0, bins_y_ = 0;
  std::vector<std::uint32_t> starts_;  // bins_x_ * bins_y_ + 1 offsets into items_ (CSR layout)
  std::vector<std::uint32_t> items_;
};

}  // namespace engine
