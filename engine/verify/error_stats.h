#pragma once
// Error = machined - design at every cell of the part (paper Sec. 4, Figs. 12-14):
//
//     error > allowance          under-cut beyond the allowance (yellow): material left
//     -tolerance <= error <= allowance   within the allowance (green)
//     error < -tolerance         gouge / over-cut (red): the cutter went into the part
//
// `gouge_tolerance_mm` absorbs only the program's coordinate rounding (0.001 mm words), not machining error.
// Cells outside the design (NaN design height) do not count; cells never reached stay at the stock top and
// count as under-cut and against coverage.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "engine/verify/zmap.h"

namespace engine {

enum class CellVerdict : std::uint8_t { Outside, Within, Undercut, Gouge };

/// The verdict for one cell's error (NaN = outside the design).
inline CellVerdict classify_error(double error_mm, double allowance_mm, double gouge_tolerance_mm) {
  if (error_mm != error_mm) return CellVerdict::Outside;
  if (error_mm < -gouge_tolerance_mm) return CellVerdict::Gouge;
  return error_mm > allowance_mm ? CellVerdict::Undercut : CellVerdict::Within;
}

struct ErrorStats {
  double allowance_mm = 0, gouge_tolerance_mm = 0;
  double max_undercut_mm = 0;  // largest positive error (0 if none)
  // The same under-cut along the design's normal (vertical error x cos slope): the direction the scallop height
  // is defined in. On a flank of slope a a scallop of h shows as h / cos a along Z. Equal to the vertical
  // figures when no normals were given.
  double max_undercut_normal_mm = 0, p99_undercut_normal_mm = 0, within_allowance_normal_pct = 0;
  double p99_undercut_mm = 0;   // 99th percentile of max(error, 0) over the part's cells
  double mean_undercut_mm = 0;  // mean of max(error, 0) over the part's cells
  double max_overcut_mm = 0;    // largest gouge depth, as a positive number (0 if none)
  double within_allowance_pct = 0, undercut_pct = 0, gouge_pct = 0;
  double coverage_pct = 0;  // part cells the cutter reached (went below the stock top)
  std::size_t part_cells = 0, reached_cells = 0, rapid_cut_cells = 0;
  // Where the worst cells are (cell centre X, Y; NaN when there is no under-cut / over-cut): a machinist
  // inspects or re-cuts there.
  double max_undercut_normal_x_mm = std::nan(""), max_undercut_normal_y_mm = std::nan("");
  double max_overcut_x_mm = std::nan(""), max_overcut_y_mm = std::nan("");
};

/// The error field (machined - design; NaN outside the design), same indexing as the grid.
std::vector<double> error_field(const ZMap& machined, const std::vector<double>& design_top_mm);

/// Statistics of `error_mm` (from error_field) against the allowance; `machined` gives reach and rapid cuts;
/// `top_normal_z` (rasterise_design's, same indexing; may be null) gives the figures along the normal.
/// Throws common::InputError when no cell of the grid lies on the part.
ErrorStats error_stats(const ZMap& machined, const std::vector<double>& error_mm, double allowance_mm,
                       double gouge_tolerance_mm, const std::vector<float>* top_normal_z = nullptr);

}  // namespace engine
