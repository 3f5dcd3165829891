#include "engine/verify/error_map_png.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "common/error.h"
#include "support/temp_dir.h"

namespace engine {
namespace {

// A 200 x 100 cell field: left half within, right half under-cut, one gouge cell, top row off the part.
struct Field {
  ZMapGrid grid = ZMapGrid::covering(0, 20, 0, 10, 0.1);
  ZMap map{grid, 1.0};
  std::vector<double> error;
  ErrorStats stats;
  Field() {
    std::vector<double> design(grid.cell_count(), 0.0);
    for (int i = 0; i < grid.cells_x; ++i) design[grid.index(i, grid.cells_y - 1)] = std::nan("");
    for (int j = 0; j < grid.cells_y; ++j) {
      for (int i = 0; i < grid.cells_x; ++i) map.lower(grid.index(i, j), i < 100 ? 0.01 : 0.3, false);
    }
    map.lower(grid.index(150, 50), -0.2, false);
    map.lower(grid.index(30, 60), -0.1, true);  // a rapid through the part
    error = error_field(map, design);
    stats = error_stats(map, error, 0.05, 0.002);
  }
  // Pixel of cell (i, j) in the picture (+Y up).
  std::pair<int, int> pixel_of(const ErrorMapLayout& l, int i, int j) const {
    return {l.map_x_px + i * l.px_per_cell / l.cells_per_px + l.px_per_cell / 2,
            l.map_y_px + l.map_h_px - 1 - (j * l.px_per_cell / l.cells_per_px) - l.px_per_cell / 2};
  }
};

bool hue_is(Rgb c, Rgb base) {
  // Hill shading scales the colour by 0.6 .. 1.0: compare the ratios.
  const double f = static_cast<double>(c.r + c.g + c.b) / (base.r + base.g + base.b);
  return f > 0.55 && f < 1.05 && std::abs(c.r - base.r * f) < 4 && std::abs(c.g - base.g * f) < 4 &&
         std::abs(c.b - base.b * f) < 4;
}

TEST(ErrorMapPngTest, DecodesWithTheLayoutSizeAndTheVerdictColours) {
  const Field f;
  const test_support::TempDir dir;
  const auto path = dir.path() / "map.png";
  write_error_map_png(path, f.map, f.error, f.stats, "TEST 1");
  const RgbImage png = read_png(path);
  const ErrorMapLayout l = error_map_layout(f.grid);
  EXPECT_EQ(png.width(), l.width_px);
  EXPECT_EQ(png.height(), l.height_px);
  EXPECT_EQ(l.px_per_cell, 3);  // 200 cells enlarged to 600 px
  EXPECT_EQ(l.map_w_px, 600);
  const auto [gx, gy] = f.pixel_of(l, 50, 20);
  EXPECT_TRUE(hue_is(png.at(gx, gy), kWithinColour));
  const auto [ux, uy] = f.pixel_of(l, 170, 20);
  EXPECT_TRUE(hue_is(png.at(ux, uy), kUndercutColour));
  const auto [rx, ry] = f.pixel_of(l, 150, 50);
  EXPECT_TRUE(hue_is(png.at(rx, ry), kGougeColour));
  const auto [mx, my] = f.pixel_of(l, 30, 60);
  EXPECT_EQ(png.at(mx, my), kRapidCutColour);
  const auto [ox, oy] = f.pixel_of(l, 10, f.grid.cells_y - 1);
  EXPECT_EQ(png.at(ox, oy), kOutsideColour);
  // The legend and the statistics are drawn: dark ink right of the map.
  int ink = 0;
  for (int y = 0; y < png.height(); ++y) {
    for (int x = l.map_x_px + l.map_w_px + 10; x < png.width(); ++x) ink += png.at(x, y).r < 60 ? 1 : 0;
  }
  EXPECT_GT(ink, 1000);
}

TEST(ErrorMapPngTest, LargeGridsShrinkButKeepAOneCellGouge) {
  const ZMapGrid grid = ZMapGrid::covering(0, 200, 0, 100, 0.1);  // 2000 x 1000 cells
  ZMap map(grid, 1.0);
  std::vector<double> design(grid.cell_count(), 0.0);
  for (std::size_t k = 0; k < design.size(); ++k) map.lower(k, 0.01, false);
  map.lower(grid.index(1001, 501), -0.5, false);
  const std::vector<double> error = error_field(map, design);
  const ErrorStats stats = error_stats(map, error, 0.05, 0.002);
  const RgbImage image = render_error_map(map, error, stats, "LARGE");
  const ErrorMapLayout l = error_map_layout(grid);
  EXPECT_EQ(l.cells_per_px, 3);
  EXPECT_EQ(image.width(), l.width_px);
  const Rgb c = image.at(l.map_x_px + 1001 / 3, l.map_y_px + l.map_h_px - 1 - 501 / 3);
  EXPECT_TRUE(hue_is(c, kGougeColour));
}

TEST(ErrorMapPngTest, ReadingSomethingElseIsAnInputError) {
  const test_support::TempDir dir;
  EXPECT_THROW(read_png(dir.write("x.png", "not a png at all")), common::InputError);
  EXPECT_THROW(read_png(dir.path() / "missing.png"), common::InputError);
}

}  // namespace
}  // namespace engine
