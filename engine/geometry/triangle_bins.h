#pragma once
// TriangleBins: a uniform XY grid over a set of triangles. Each bin lists the triangles whose XY box overlaps
// it, sorted by falling top height, and remembers the highest of them. A drop of a ball of radius r visits the
// bins within r of (x, y) and can skip a whole bin whose top, lifted by the ball's reach at the bin's distance,
// stays below the best contact found so far (the pruning an AABB tree gets from its boxes' top heights).
//
//   +----+----+----+----+      bin size ~ r / 3, never below the typical triangle extent (a triangle is then
//   |    | .--+-.  |    |      listed in a few bins only), capped so there are at most a few million bins.
//   +----+/---+--\-+----+      Visited: every bin that meets the disc of radius r about (x, y), centre first.
//   |    |  + |   |+    |      bin bound = top + sqrt(r^2 - d^2), d = XY distance from (x, y) to the bin.
//   +----+\---+--/-+----+
//   |    | `--+-'  |    |
//   +----+----+----+----+
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "engine/geometry/drop_triangle.h"
#include "engine/core/large_array.h"

namespace engine {

/// What the bins need of a triangle: its bounding box (48 bytes, against DropTriangle's 300).
struct TriangleBox {
  double x_min, x_max, y_min, y_max, z_min, z_max;
};

/// The bounding box of a triangle's corners.
TriangleBox box_of(Vec3 a, Vec3 b, Vec3 c);

/// The boxes of prepared triangles, in their order (on every core).
LargeBuffer<TriangleBox> boxes_of(std::span<const DropTriangle> triangles);

struct BinCell {
  int column, row;
};
struct BinRange {
  int x0, x1, y0, y1;
};

class TriangleBins {
 public:
  TriangleBins() = default;
  /// Bins `triangles` (by index) for queries of radius `query_radius_mm` (>= 0; it only sets the bin size).
  TriangleBins(const std::vector<DropTriangle>& triangles, double query_radius_mm);
  /// The same from the triangles' boxes alone (by index).
  static TriangleBins of_boxes(std::span<const TriangleBox> boxes, double query_radius_mm);

  /// The triangles of the bin holding (x, y), highest z_max first; every triangle whose XY box contains (x, y)
  /// is among them. Empty outside the grid (and for NaN).
  std::span<const std::uint32_t> candidates(double x_mm, double y_mm) const;

  /// Calls visit(items, distance2_mm2, top_z_mm, bin) for every non-empty bin that meets the disc of `radius_mm`
  /// about (x, y), the bin holding (x, y) first. items: highest z_max first; distance2: squared XY distance from
  /// (x, y) to the bin's square; top_z: the highest z_max in the bin; bin: its number (bin_at). Every triangle
  /// whose XY box comes within radius_mm of (x, y) is in the visited bin that holds the box's point nearest
  /// (x, y) (cells_of): a caller that solves a triangle only there solves it once, however many bins it spans.
  template <class Visit>
  void for_each_bin_near(double x_mm, double y_mm, double radius_mm, Visit&& visit) const;

  /// The column and row of the bin holding (x, y), clamped to the grid; of bin number k.
  BinCell cell_at(double x_mm, double y_mm) const { return {cell_x(x_mm), cell_y(y_mm)}; }
  BinCell cell_of(std::size_t bin) const {
    return {static_cast<int>(bin % static_cast<std::size_t>(bins_x_)),
            static_cast<int>(bin / static_cast<std::size_t>(bins_x_))};
  }
  /// The bins a box is filed in: columns x0..x1, rows y0..y1. The box's point nearest a query q lies in the
  /// bin (clamp(q.column, x0, x1), clamp(q.row, y0, y1)) (the bin of a point is monotone in it): its home.
  BinRange cells_of(const TriangleBox& box) const;

  Vec3 bounds_min_mm() const { return bounds_min_mm_; }  // of the triangles' corners
  Vec3 bounds_max_mm() const { return bounds_max_mm_; }
  int bins_x() const { return bins_x_; }
  int bins_y() const { return bins_y_; }
  double bin_size_mm() const { return bin_size_mm_; }
  std::size_t references() const { return items_.size(); }  // total triangle entries over all bins
  /// Position of a non-empty span handed out by candidates() or for_each_bin_near() in the one array of all
  /// entries, so a caller may keep data parallel to it (DropCutter's packed boxes). An empty span from
  /// candidates() (outside the grid) has no position: its data() is null.
  std::size_t offset_of(std::span<const std::uint32_t> items) const {
    return static_cast<std::size_t>(items.data() - items_.data());
  }
  std::span<const std::uint32_t> all_items() const { return {items_.data(), items_.size()}; }
  /// The triangles filed in bin number k (< bin_count()), highest z_max first.
  std::span<const std::uint32_t> bin_items(std::size_t k) const {
    return {items_.data() + starts_[k], items_.data() + starts_[k + 1]};
  }
  std::size_t bin_count() const { return static_cast<std::size_t>(bins_x_) * static_cast<std::size_t>(bins_y_); }

 private:
  void fill(std::span<const TriangleBox> boxes, double query_radius_mm);
  int cell_x(double x_mm) const;  // clamped to the grid
  int cell_y(double y_mm) const;
  void visit_bin(std::size_t k, double distance2, auto& visit) const {
    if (starts_[k] == starts_[k + 1]) return;
    visit(std::span<const std::uint32_t>(items_.data() + starts_[k], items_.data() + starts_[k + 1]), distance2,
          top_z_mm_[k], k);
  }

  Vec3 bounds_min_mm_, bounds_max_mm_;
  double bin_size_mm_ = 1;
  int bins_x_ = 0, bins_y_ = 0;
  LargeArray<std::uint32_t> starts_;  // bins_x_ * bins_y_ + 1 offsets into items_ (CSR layout)
  LargeArray<std::uint32_t> items_;
  LargeArray<double> top_z_mm_;  // per bin: highest z_max (-inf when empty)
};

template <class Visit>
void TriangleBins::for_each_bin_near(double x_mm, double y_mm, double radius_mm, Visit&& visit) const {
  if (bins_x_ == 0 || !(std::isfinite(x_mm) && std::isfinite(y_mm))) return;
  const double size = bin_size_mm_, ox = bounds_min_mm_.x, oy = bounds_min_mm_.y;
  const double fx0 = std::floor((x_mm - radius_mm - ox) / size), fx1 = std::floor((x_mm + radius_mm - ox) / size);
  const double fy0 = std::floor((y_mm - radius_mm - oy) / size), fy1 = std::floor((y_mm + radius_mm - oy) / size);
  if (fx1 < 0 || fy1 < 0 || fx0 >= bins_x_ || fy0 >= bins_y_) return;
  const int i0 = std::max(0, static_cast<int>(fx0)), i1 = std::min(bins_x_ - 1, static_cast<int>(fx1));
  const int j0 = std::max(0, static_cast<int>(fy0)), j1 = std::min(bins_y_ - 1, static_cast<int>(fy1));
  const int ic = cell_x(x_mm), jc = cell_y(y_mm);
  const double r2 = radius_mm * radius_mm;
  auto axis_gap = [](double v, double lo, double hi) { return v < lo ? lo - v : (v > hi ? v - hi : 0.0); };
  auto distance2 = [&](int i, int j) {
    const double dx = axis_gap(x_mm, ox + i * size, ox + (i + 1) * size);
    const double dy = axis_gap(y_mm, oy + j * size, oy + (j + 1) * size);
    return dx * dx + dy * dy;
  };
  const bool centre_inside = ic >= i0 && ic <= i1 && jc >= j0 && jc <= j1;
  if (centre_inside) visit_bin(static_cast<std::size_t>(jc) * bins_x_ + ic, distance2(ic, jc), visit);
  for (int j = j0; j <= j1; ++j) {
    for (int i = i0; i <= i1; ++i) {
      if (centre_inside && i == ic && j == jc) continue;
      const double d2 = distance2(i, j);
      if (d2 > r2) continue;
      visit_bin(static_cast<std::size_t>(j) * bins_x_ + i, d2, visit);
    }
  }
}

}  // namespace engine
