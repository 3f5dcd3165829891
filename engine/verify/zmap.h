#pragma once
// ZMap: the machined surface as one height per grid cell (a Z-map, paper Sec. 4), over the part's XY extent.
//
//   y_min + (j + 0.5) cell  +---+---+---+      heights_mm()[j * cells_x + i] is the lowest z any cutter reached
//                           | . | . | . |      above the centre (x_mm(i), y_mm(j)) of cell (i, j); it starts at
//                           +---+---+---+      stock_top_mm (above the stock), so a cell still at stock top was
//   x_min + (i + 0.5) cell -^                  never reached by the cutter.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace engine {

struct ZMapGrid {
  double x_min_mm = 0, y_min_mm = 0, cell_mm = 1;
  int cells_x = 0, cells_y = 0;

  /// The grid of cells of `cell_mm` covering [x_min, x_max] x [y_min, y_max] (at least one cell per side).
  /// Throws common::InputError for a cell size that is not positive or a grid above `max_cells` cells.
  static ZMapGrid covering(double x_min_mm, double x_max_mm, double y_min_mm, double y_max_mm, double cell_mm,
                           std::size_t max_cells = 64'000'000);
  double x_mm(int i) const { return x_min_mm + (i + 0.5) * cell_mm; }
  double y_mm(int j) const { return y_min_mm + (j + 0.5) * cell_mm; }
  std::size_t index(int i, int j) const { return static_cast<std::size_t>(j) * cells_x + i; }
  std::size_t cell_count() const { return static_cast<std::size_t>(cells_x) * cells_y; }
  /// Columns [i0, i1] whose centres lie within [x_lo, x_hi]; false when there are none.
  bool columns_within(double x_lo_mm, double x_hi_mm, int& i0, int& i1) const;
  /// Rows [j0, j1] whose centres lie within [y_lo, y_hi]; false when there are none.
  bool rows_within(double y_lo_mm, double y_hi_mm, int& j0, int& j1) const;
};

class ZMap {
 public:
  /// Every cell at `stock_top_mm`, nothing cut by a rapid yet.
  ZMap(const ZMapGrid& grid, double stock_top_mm);

  const ZMapGrid& grid() const { return grid_; }
  double stock_top_mm() const { return stock_top_mm_; }
  const std::vector<double>& heights_mm() const { return heights_mm_; }
  double height_mm(int i, int j) const { return heights_mm_[grid_.index(i, j)]; }
  /// Whether a cutter ever went below the stock top above cell (i, j).
  bool reached(int i, int j) const { return height_mm(i, j) < stock_top_mm_; }
  /// 1 where a rapid (G0) removed material (lowered the cell by more than 1e-6 mm): a crash.
  const std::vector<std::uint8_t>& rapid_cut() const { return rapid_cut_; }

  /// Lowers cell `index` to `z_mm` if that is lower; `rapid` marks a material-removing rapid.
  void lower(std::size_t index, double z_mm, bool rapid) {
    double& h = heights_mm_[index];
    if (z_mm < h) {
      if (rapid && z_mm < h - 1e-6) rapid_cut_[index] = 1;
      h = z_mm;
    }
  }

 private:
  ZMapGrid grid_;
  double stock_top_mm_;
  std::vector<double> heights_mm_;
  std::vector<std::uint8_t> rapid_cut_;
};

}  // namespace engine
