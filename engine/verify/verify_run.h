#pragma once
// One verification, the chain spelled out once (the verify command and bench table1 both use it):
//   design mesh -> bounds -> Z-map grid over its XY extent, stock top = part top + stock_mm
//               -> design top rasterised on the grid
//   moves (G-code reader, simulator trace or a ToolPath) -> ZMapCutter (in parallel) -> machined Z-map
//   machined - design -> error field -> statistics, along Z and along the design's normal (and the PNG, by the
//   caller; it shows the vertical error)
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "engine/core/tri_mesh.h"
#include "engine/toolpath/move_sink.h"
#include "engine/verify/cutter_profile.h"
#include "engine/verify/error_stats.h"
#include "engine/verify/zmap.h"
#include "engine/verify/zmap_cutter.h"

namespace engine {

struct VerifyRequest {
  std::string cutter = "ball";  // ball | flat | bull
  double radius_mm = 0;
  double corner_radius_mm = 0;  // bull-nose only
  double allowance_mm = 0.05;
  double gouge_tolerance_mm = 0.002;  // coordinate rounding of 0.001 mm words, not machining error
  double grid_mm = 0;                 // 0: the longer side of the part / 1000, at least 0.01 mm
  double stock_mm = 0.5;              // stock top above the part's highest point
};

struct VerifyResult {
  ZMap machined{ZMapGrid{}, 0.0};  // empty until verify_moves fills it
  std::vector<double> design_top_mm;
  std::vector<float> design_normal_z;  // cos of the slope of the triangle giving each cell its top
  std::vector<double> error_mm;
  ErrorStats stats;
  ZMapCutTotals totals;
  double seconds = 0;  // grid, rasterising, cutting and statistics (wall)
};

/// Feeds a program's moves into the sink it is given (begin(), moves, end()); throws on bad input.
using MoveSource = std::function<void(MoveSink&)>;

/// Throws common::InputError naming the option for a bad request (cutter, radius, allowance, grid, stock).
void check_verify_request(const VerifyRequest& request);

/// Verifies the moves of `source` against `design_mesh`. Throws common::InputError for a bad request (radius,
/// allowance, grid) or a design with no faces; errors of `source` pass through.
VerifyResult verify_moves(const TriMesh& design_mesh, const VerifyRequest& request, const MoveSource& source);

/// The tool tip's assumed start for programs: above the part's centre, `clearance_mm` over the stock top.
Vec3 verify_start_tip_mm(const TriMesh& design_mesh, const VerifyRequest& request, double clearance_mm = 50);

}  // namespace engine
