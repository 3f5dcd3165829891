#include "engine/verify/verify_run.h"

#include <chrono>
#include <cmath>
#include <sstream>

#include "common/error.h"
#include "engine/verify/design_raster.h"

namespace engine {
void check_verify_request(const VerifyRequest& r) {
  const auto bad = [](const char* what, double value) {
    std::ostringstream s;
    s << what << " must be a non-negative number of mm, got " << value;
    throw common::InputError(s.str());
  };
  if (!(r.allowance_mm >= 0) || !std::isfinite(r.allowance_mm)) bad("--allowance", r.allowance_mm);
  if (!(r.gouge_tolerance_mm >= 0) || !std::isfinite(r.gouge_tolerance_mm))
    bad("--gouge-tolerance", r.gouge_tolerance_mm);
  if (!(r.grid_mm >= 0) || !std::isfinite(r.grid_mm)) bad("--grid", r.grid_mm);
  if (!(r.stock_mm >= 0) || !std::isfinite(r.stock_mm)) bad("--stock", r.stock_mm);
  make_cutter(r.cutter, r.radius_mm, r.corner_radius_mm);  // throws for a bad cutter
}

Vec3 verify_start_tip_mm(const TriMesh& design_mesh, const VerifyRequest& request, double clearance_mm) {
  const MeshBounds b = mesh_bounds(design_mesh);
  return {0.5 * (b.x_min_mm + b.x_max_mm), 0.5 * (b.y_min_mm + b.y_max_mm),
          b.z_max_mm + request.stock_mm + clearance_mm};
}

VerifyResult verify_moves(const TriMesh& design_mesh, const VerifyRequest& request, const MoveSource& source) {
  const auto started = std::chrono::steady_clock::now();
  check_verify_request(request);
  const std::unique_ptr<CutterProfile> cutter =
      make_cutter(request.cutter, request.radius_mm, request.corner_radius_mm);
  const MeshBounds b = mesh_bounds(design_mesh);
  const double longer = std::max(b.x_max_mm - b.x_min_mm, b.y_max_mm - b.y_min_mm);
  const double cell = request.grid_mm > 0 ? request.grid_mm : std::max(0.01, longer / 1000);
  const ZMapGrid grid = ZMapGrid::covering(b.x_min_mm, b.x_max_mm, b.y_min_mm, b.y_max_mm, cell);
  VerifyResult result{ZMap(grid, b.z_max_mm + request.stock_mm), {}, {}, {}, {}, {}, 0};
  result.design_top_mm = rasterise_design(design_mesh, grid, &result.design_normal_z);
  ZMapCutter cutter_sink(result.machined, *cutter);
  source(cutter_sink);
  result.totals = cutter_sink.totals();
  result.error_mm = error_field(result.machined, result.design_top_mm);
  result.stats = error_stats(result.machined, result.error_mm, request.allowance_mm, request.gouge_tolerance_mm,
                             &result.design_normal_z);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return result;
}

}  // namespace engine
