#include "app/jobs/verify_report.h"

namespace app {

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
          {"max_overcut_mm", s.max_overcut_mm},
          {"within_allowance_pct", s.within_allowance_pct},
          {"coverage_pct", s.coverage_pct},
          {"rapid_cut_cells", s.rapid_cut_cells},
          {"grid_mm", result.machined.grid().cell_mm},
          {"seconds", result.seconds}};
}

}  // namespace app
