#include "app/jobs/verify_report.h"

#include <cmath>

namespace app {
namespace {

// [x, y] of a worst cell, or null when there is none.
nlohmann::json cell_xy(double x_mm, double y_mm) {
  if (std::isnan(x_mm)) return nullptr;
  return {x_mm, y_mm};
}

}  // namespace

nlohmann::json verify_stats_json(const engine::VerifyResult& result) {
  const engine::ErrorStats& s = result.stats;
  return {{"allowance_mm", s.allowance_mm},
          {"gouge_tolerance_mm", s.gouge_tolerance_mm},
          {"max_undercut_mm", s.max_undercut_mm},
          {"p99_undercut_mm", s.p99_undercut_mm},
          {"mean_undercut_mm", s.mean_undercut_mm},
          {"max_undercut_normal_mm", s.max_undercut_normal_mm},
          {"p99_undercut_normal_mm", s.p99_undercut_normal_mm},
          {"within_allowance_normal_pct", s.within_allowance_normal_pct},
          {"max_undercut_normal_at_mm", cell_xy(s.max_undercut_normal_x_mm, s.max_undercut_normal_y_mm)},
          {"max_overcut_mm", s.max_overcut_mm},
          {"max_overcut_at_mm", cell_xy(s.max_overcut_x_mm, s.max_overcut_y_mm)},
          {"within_allowance_pct", s.within_allowance_pct},
          {"coverage_pct", s.coverage_pct},
          {"rapid_cut_cells", s.rapid_cut_cells},
          {"grid_mm", result.machined.grid().cell_mm},
          {"seconds", result.seconds}};
}

}  // namespace app
