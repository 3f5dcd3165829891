#include "engine/verify/error_map_png.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "engine/verify/bitmap_font.h"

namespace engine {
namespace {

constexpr int kText = 2;  // font scale: glyphs 10 x 14 px
constexpr int kMargin = 14, kTitleH = 36, kPanelW = 300, kBottomH = 56, kLineH = 22;
constexpr Rgb kInk{20, 20, 20};

std::string fixed(double value, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

int severity(CellVerdict v) {
  switch (v) {
    case CellVerdict::Gouge:
      return 3;
    case CellVerdict::Undercut:
      return 2;
    case CellVerdict::Within:
      return 1;
    case CellVerdict::Outside:
      return 0;
  }
  return 0;
}

Rgb colour_of(CellVerdict v) {
  switch (v) {
    case CellVerdict::Gouge:
      return kGougeColour;
    case CellVerdict::Undercut:
      return kUndercutColour;
    case CellVerdict::Within:
      return kWithinColour;
    case CellVerdict::Outside:
      return kOutsideColour;
  }
  return kOutsideColour;
}

// Hill shade from the machined surface's slope at cell (i, j): light from the upper left.
double shade(const ZMap& m, int i, int j) {
  const ZMapGrid& g = m.grid();
  const int il = std::max(0, i - 1), ir = std::min(g.cells_x - 1, i + 1);
  const int jd = std::max(0, j - 1), ju = std::min(g.cells_y - 1, j + 1);
  const double dzdx = (m.height_mm(ir, j) - m.height_mm(il, j)) / (std::max(1, ir - il) * g.cell_mm);
  const double dzdy = (m.height_mm(i, ju) - m.height_mm(i, jd)) / (std::max(1, ju - jd) * g.cell_mm);
  const double nx = -dzdx, ny = -dzdy, nz = 1, n = std::sqrt(nx * nx + ny * ny + nz * nz);
  const double lit = (-0.5 * nx + 0.5 * ny + 0.707 * nz) / (n * std::sqrt(0.25 + 0.25 + 0.5));
  return 0.6 + 0.4 * std::clamp(lit, 0.0, 1.0);
}

Rgb scaled(Rgb c, double f) {
  return {static_cast<std::uint8_t>(c.r * f), static_cast<std::uint8_t>(c.g * f), static_cast<std::uint8_t>(c.b * f)};
}

// 1, 2 or 5 times a power of ten, near a quarter of `extent_mm`.
double nice_length_mm(double extent_mm) {
  const double target = extent_mm / 4, power = std::pow(10.0, std::floor(std::log10(target)));
  for (const double f : {5.0, 2.0, 1.0}) {
    if (f * power <= target) return f * power;
  }
  return power;
}

void draw_map(RgbImage& img, const ErrorMapLayout& l, const ZMap& m, const std::vector<double>& error_mm,
              const ErrorStats& s) {
  const ZMapGrid& g = m.grid();
  for (int py = 0; py < l.map_h_px; ++py) {
    for (int px = 0; px < l.map_w_px; ++px) {
      // Pixel -> block of cells (y flipped: +Y up).
      const int i0 = px * l.cells_per_px / l.px_per_cell;
      const int jt = (l.map_h_px - 1 - py) * l.cells_per_px / l.px_per_cell;
      CellVerdict worst = CellVerdict::Outside;
      bool rapid = false;
      int wi = i0, wj = jt;
      for (int j = jt; j < std::min(g.cells_y, jt + l.cells_per_px); ++j) {
        for (int i = i0; i < std::min(g.cells_x, i0 + l.cells_per_px); ++i) {
          const CellVerdict v = classify_error(error_mm[g.index(i, j)], s.allowance_mm, s.gouge_tolerance_mm);
          if (severity(v) > severity(worst)) {
            worst = v;
            wi = i;
            wj = j;
          }
          rapid = rapid || (v != CellVerdict::Outside && m.rapid_cut()[g.index(i, j)] != 0);
        }
      }
      Rgb c = worst == CellVerdict::Outside ? kOutsideColour : scaled(colour_of(worst), shade(m, wi, wj));
      if (rapid) c = kRapidCutColour;  // a crash shows whatever the depth
      img.set(l.map_x_px + px, l.map_y_px + py, c);
    }
  }
}

void draw_scale_bar(RgbImage& img, const ErrorMapLayout& l, const ZMapGrid& g) {
  const double extent_mm = g.cells_x * g.cell_mm;
  const double length_mm = nice_length_mm(extent_mm);
  const int length_px = static_cast<int>(std::lround(length_mm / g.cell_mm * l.px_per_cell / l.cells_per_px));
  const int x = l.map_x_px, y = l.map_y_px + l.map_h_px + 16;
  img.fill_rect(x, y, length_px, 5, kInk);
  img.fill_rect(x, y - 5, 2, 15, kInk);
  img.fill_rect(x + length_px - 2, y - 5, 2, 15, kInk);
  const std::string label = fixed(length_mm, length_mm < 1 ? 1 : 0) + " MM";
  draw_text(img, x + length_px + 10, y - 4, label, kInk, kText);
}

void draw_legend(RgbImage& img, const ErrorMapLayout& l, const ErrorStats& s, double grid_mm) {
  const int x = l.map_x_px + l.map_w_px + 20;
  int y = l.map_y_px;
  const auto swatch = [&](Rgb c, const std::string& line1, const std::string& line2) {
    img.fill_rect(x, y, 18, 18, c);
    draw_text(img, x + 26, y + 2, line1, kInk, kText);
    if (!line2.empty()) draw_text(img, x + 26, y + 2 + kLineH, line2, kInk, kText);
    y += line2.empty() ? kLineH + 6 : 2 * kLineH + 6;
  };
  const std::string a = fixed(s.allowance_mm, 3), t = fixed(s.gouge_tolerance_mm, 3);
  swatch(kWithinColour, "WITHIN ALLOWANCE", "-" + t + " TO " + a + " MM");
  swatch(kUndercutColour, "UNDER-CUT > " + a + " MM", "");
  swatch(kGougeColour, "GOUGE < -" + t + " MM", "");
  swatch(kRapidCutColour, "RAPID (G0) THROUGH", "MATERIAL: CRASH");
  swatch(kOutsideColour, "OFF THE PART", "");
  y += 10;
  for (const std::string& line :
       {"MAX UNDER-CUT " + fixed(s.max_undercut_mm, 3) + " MM", "MAX OVER-CUT  " + fixed(s.max_overcut_mm, 3) + " MM",
        "P99 UNDER-CUT " + fixed(s.p99_undercut_mm, 3) + " MM", "WITHIN   " + fixed(s.within_allowance_pct, 2) + " %",
        "COVERAGE " + fixed(s.coverage_pct, 2) + " %", "GRID " + fixed(grid_mm, 3) + " MM, +Y UP"}) {
    draw_text(img, x, y, line, kInk, kText);
    y += kLineH;
  }
}

}  // namespace

ErrorMapLayout error_map_layout(const ZMapGrid& grid) {
  ErrorMapLayout l;
  const int n = std::max(grid.cells_x, grid.cells_y);
  if (n > 800) {
    l.cells_per_px = (n + 799) / 800;
  } else {
    l.px_per_cell = std::max(1, 600 / n);
  }
  l.map_w_px = (grid.cells_x * l.px_per_cell + l.cells_per_px - 1) / l.cells_per_px;
  l.map_h_px = (grid.cells_y * l.px_per_cell + l.cells_per_px - 1) / l.cells_per_px;
  l.map_x_px = kMargin;
  l.map_y_px = kTitleH;
  l.width_px = kMargin + l.map_w_px + 20 + kPanelW + kMargin;
  l.height_px = kTitleH + std::max(l.map_h_px, 16 * kLineH) + kBottomH;  // the legend's height
  return l;
}

RgbImage render_error_map(const ZMap& machined, const std::vector<double>& error_mm, const ErrorStats& stats,
                          const std::string& title) {
  const ErrorMapLayout l = error_map_layout(machined.grid());
  RgbImage img(l.width_px, l.height_px);
  draw_text(img, kMargin, 10, title, kInk, kText);
  draw_map(img, l, machined, error_mm, stats);
  draw_scale_bar(img, l, machined.grid());
  draw_legend(img, l, stats, machined.grid().cell_mm);
  return img;
}

void write_error_map_png(const std::filesystem::path& path, const ZMap& machined, const std::vector<double>& error_mm,
                         const ErrorStats& stats, const std::string& title) {
  write_png(path, render_error_map(machined, error_mm, stats, title));
}

}  // namespace engine
