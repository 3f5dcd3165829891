#include "engine/verify/zmap.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "common/error.h"

namespace engine {
namespace {

// Indices k in [0, count) with lo <= origin + (k + 0.5) cell <= hi.
bool index_range(double origin, double cell, int count, double lo, double hi, int& k0, int& k1) {
  if (!(lo <= hi)) return false;
  const double first = std::ceil((lo - origin) / cell - 0.5), last = std::floor((hi - origin) / cell - 0.5);
  if (last < 0 || first > count - 1) return false;
  k0 = static_cast<int>(std::max(0.0, first));
  k1 = static_cast<int>(std::min(static_cast<double>(count - 1), last));
  return k0 <= k1;
}

}  // namespace

ZMapGrid ZMapGrid::covering(double x_min_mm, double x_max_mm, double y_min_mm, double y_max_mm, double cell_mm,
                            std::size_t max_cells) {
  if (!(cell_mm > 0) || !std::isfinite(cell_mm)) {
    std::ostringstream s;
    s << "grid cell size must be a positive number of mm, got " << cell_mm;
    throw common::InputError(s.str());
  }
  ZMapGrid g;
  g.cell_mm = cell_mm;
  g.x_min_mm = x_min_mm;
  g.y_min_mm = y_min_mm;
  const double nx = std::max(1.0, std::ceil((x_max_mm - x_min_mm) / cell_mm - 1e-9));
  const double ny = std::max(1.0, std::ceil((y_max_mm - y_min_mm) / cell_mm - 1e-9));
  if (!(nx * ny <= static_cast<double>(max_cells))) {
    std::ostringstream s;
    s << "grid of " << cell_mm << " mm over " << (x_max_mm - x_min_mm) << " x " << (y_max_mm - y_min_mm) << " mm needs "
      << nx * ny << " cells (at most " << max_cells << "): use a larger --grid";
    throw common::InputError(s.str());
  }
  g.cells_x = static_cast<int>(nx);
  g.cells_y = static_cast<int>(ny);
  return g;
}

bool ZMapGrid::columns_within(double x_lo_mm, double x_hi_mm, int& i0, int& i1) const {
  return index_range(x_min_mm, cell_mm, cells_x, x_lo_mm, x_hi_mm, i0, i1);
}

bool ZMapGrid::rows_within(double y_lo_mm, double y_hi_mm, int& j0, int& j1) const {
  return index_range(y_min_mm, cell_mm, cells_y, y_lo_mm, y_hi_mm, j0, j1);
}

ZMap::ZMap(const ZMapGrid& grid, double stock_top_mm)
    : grid_(grid),
      stock_top_mm_(stock_top_mm),
      heights_mm_(grid.cell_count(), stock_top_mm),
      rapid_cut_(grid.cell_count(), 0) {}

}  // namespace engine
