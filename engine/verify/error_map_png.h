#pragma once
// The error-map picture of the paper's Figs. 12-14, readable without the report:
//
//   +-----------------------------------------------------------+
//   | TITLE                                                     |
//   | +-------------------------+  [green]  WITHIN ALLOWANCE    |
//   | |  part seen from above   |           -0.002 TO 0.080 MM  |
//   | |  (+Y up, +X right),     |  [yellow] UNDER-CUT > 0.080 MM|
//   | |  one colour per cell,   |  [red]    GOUGE < -0.002 MM   |
//   | |  hill-shaded            |  [magenta] RAPID THROUGH ...  |
//   | |                         |  [grey]   OFF THE PART        |
//   | +-------------------------+  MAX UNDER-CUT / OVER-CUT,    |
//   | |----| 10 MM  (scale bar)    WITHIN %, COVERAGE %, GRID   |
//   +-----------------------------------------------------------+
// Grids longer than 800 cells are shown at one pixel per k x k cells, the worst verdict of the block winning
// (gouge over under-cut over within), so a one-cell gouge still shows; small grids are enlarged to ~600 px.
#include <filesystem>
#include <string>
#include <vector>

#include "engine/verify/error_stats.h"
#include "engine/verify/rgb_image.h"
#include "engine/verify/zmap.h"

namespace engine {

inline constexpr Rgb kWithinColour{40, 170, 60};
inline constexpr Rgb kUndercutColour{240, 200, 20};
inline constexpr Rgb kGougeColour{220, 30, 30};
inline constexpr Rgb kOutsideColour{205, 205, 205};
inline constexpr Rgb kRapidCutColour{230, 0, 230};  // a G0 removed material here (ZMap::rapid_cut)

struct ErrorMapLayout {
  int width_px = 0, height_px = 0;
  int map_x_px = 0, map_y_px = 0, map_w_px = 0, map_h_px = 0;
  int cells_per_px = 1, px_per_cell = 1;  // one of them is 1
};

/// Where everything goes for a grid of `grid` (the PNG's size is width_px x height_px).
ErrorMapLayout error_map_layout(const ZMapGrid& grid);

/// The picture of `error_mm` (from error_field) on `machined`'s grid, with legend, statistics and scale bar.
RgbImage render_error_map(const ZMap& machined, const std::vector<double>& error_mm, const ErrorStats& stats,
                          const std::string& title);

/// render_error_map written as a PNG file (atomically).
void write_error_map_png(const std::filesystem::path& path, const ZMap& machined, const std::vector<double>& error_mm,
                         const ErrorStats& stats, const std::string& title);

}  // namespace engine
