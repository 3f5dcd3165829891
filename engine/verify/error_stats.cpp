#include "engine/verify/error_stats.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/error.h"

namespace engine {

std::vector<double> error_field(const ZMap& machined, const std::vector<double>& design_top_mm) {
  const auto& h = machined.heights_mm();
  std::vector<double> error(h.size(), std::numeric_limits<double>::quiet_NaN());
  for (std::size_t k = 0; k < h.size() && k < design_top_mm.size(); ++k) {
    if (!std::isnan(design_top_mm[k])) error[k] = h[k] - design_top_mm[k];
  }
  return error;
}

namespace {

// The 99th percentile of `values` (one per part cell; reordered).
double p99(std::vector<double>& values) {
  const double n = static_cast<double>(values.size());
  const std::size_t rank = std::min(values.size() - 1, static_cast<std::size_t>(std::ceil(0.99 * n)) - 1);
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(rank), values.end());
  return values[rank];
}

// The centre of cell `k` (left NaN for k = the cell count: no such cell).
void locate_cell(const ZMapGrid& grid, std::size_t k, double* x_mm, double* y_mm) {
  if (k >= grid.cell_count()) return;
  const auto columns = static_cast<std::size_t>(grid.cells_x);
  *x_mm = grid.x_mm(static_cast<int>(k % columns));
  *y_mm = grid.y_mm(static_cast<int>(k / columns));
}

}  // namespace

ErrorStats error_stats(const ZMap& machined, const std::vector<double>& error_mm, double allowance_mm,
                       double gouge_tolerance_mm, const std::vector<float>* top_normal_z) {
  ErrorStats s;
  s.allowance_mm = allowance_mm;
  s.gouge_tolerance_mm = gouge_tolerance_mm;
  std::vector<double> undercut, undercut_normal;
  undercut.reserve(error_mm.size());
  undercut_normal.reserve(error_mm.size());
  std::size_t within = 0, under = 0, gouge = 0, within_normal = 0;
  double sum = 0;
  std::size_t worst_under = error_mm.size(), worst_over = error_mm.size();
  const auto& heights = machined.heights_mm();
  for (std::size_t k = 0; k < error_mm.size(); ++k) {
    const double e = error_mm[k];
    if (std::isnan(e)) continue;
    ++s.part_cells;
    if (heights[k] < machined.stock_top_mm()) ++s.reached_cells;
    if (machined.rapid_cut()[k]) ++s.rapid_cut_cells;
    switch (classify_error(e, allowance_mm, gouge_tolerance_mm)) {
      case CellVerdict::Within:
        ++within;
        break;
      case CellVerdict::Undercut:
        ++under;
        break;
      case CellVerdict::Gouge:
        ++gouge;
        break;
      case CellVerdict::Outside:
        break;
    }
    const double u = std::max(0.0, e);
    s.max_undercut_mm = std::max(s.max_undercut_mm, u);
    if (-e > s.max_overcut_mm) {
      s.max_overcut_mm = -e;
      worst_over = k;
    }
    sum += u;
    undercut.push_back(u);
    // Along the normal: a cell without a normal (none given, or a vertical triangle) keeps its vertical error.
    const double nz = top_normal_z != nullptr && std::isfinite((*top_normal_z)[k]) ? (*top_normal_z)[k] : 1.0;
    const double un = u * nz;
    if (un > s.max_undercut_normal_mm) {
      s.max_undercut_normal_mm = un;
      worst_under = k;
    }
    undercut_normal.push_back(un);
    if (classify_error(e < 0 ? e : un, allowance_mm, gouge_tolerance_mm) == CellVerdict::Within) ++within_normal;
  }
  if (s.part_cells == 0) throw common::InputError("no cell of the Z-map grid lies on the design mesh");
  const double n = static_cast<double>(s.part_cells);
  s.mean_undercut_mm = sum / n;
  s.p99_undercut_mm = p99(undercut);
  s.p99_undercut_normal_mm = p99(undercut_normal);
  s.within_allowance_normal_pct = 100.0 * within_normal / n;
  s.within_allowance_pct = 100.0 * within / n;
  s.undercut_pct = 100.0 * under / n;
  s.gouge_pct = 100.0 * gouge / n;
  s.coverage_pct = 100.0 * s.reached_cells / n;
  locate_cell(machined.grid(), worst_under, &s.max_undercut_normal_x_mm, &s.max_undercut_normal_y_mm);
  locate_cell(machined.grid(), worst_over, &s.max_overcut_x_mm, &s.max_overcut_y_mm);
  return s;
}

}  // namespace engine
