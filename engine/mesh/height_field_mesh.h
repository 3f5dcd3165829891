#pragma once
// Height-field meshes z = f(x, y) on a rectangular grid: the surfaces the tests, the benchmarks and the
// bundled samples in data/ are generated from (a convex dome, a concave bowl, a saddle, two separate areas,
// a holed plate, a jittered or long-thin triangulation, a face-like free-form part).
//
//   (x_min,y_max) +--+--+--+   each grid cell is split into two triangles along one diagonal,
//                 | /| /| /|   faces are oriented with normals towards +Z.
//                 |/ |/ |/ |   `keep(x, y)` drops cells whose centre it rejects (holes, separate areas).
//   (x_min,y_min) +--+--+--+ (x_max,y_min)
#include <cstdint>
#include <functional>
#include <string>

#include "engine/core/tri_mesh.h"

namespace engine {

struct GridSpec {
  double x_min_mm = -50, x_max_mm = 50;
  double y_min_mm = -50, y_max_mm = 50;
  int cells_x = 100, cells_y = 100;  // faces = 2 * cells_x * cells_y (fewer with `keep`)
  double jitter = 0;                 // interior vertices moved by up to jitter * cell size in x and y
  std::uint32_t seed = 1;            // jitter is reproducible
};

using HeightFunction = std::function<double(double x_mm, double y_mm)>;
using CellFilter = std::function<bool(double x_mm, double y_mm)>;

/// Triangulates z = height(x, y) over `grid`; cells rejected by `keep` are left out and unused vertices
/// are not created. Known limits: one diagonal direction; no vertices shared across a dropped cell's gap.
TriMesh make_height_field_mesh(const HeightFunction& height, const GridSpec& grid, const CellFilter& keep = {});

/// The named test surfaces, each about 100 mm across, centred on the origin, with `cells` cells per side.
/// dome: sphere R 80 (convex); bowl: sphere R -80 (concave); saddle: z = (x^2 - y^2) / 160;
/// two-areas: two separate dome patches; holed: a dome with a round hole; face: a free-form part with steep
/// and flat areas; jittered: the dome with jitter 0.3; long-thin: the dome on a 4 x (cells*8) grid of
/// long thin triangles (as a CAD export makes); steep-bowl: a sphere's inside, R 45, walls to 78 degrees;
/// dumbbell: two round islands joined by a narrow neck (the levels split); scan: the dome jittered with
/// 0.01 mm of height noise; cad-boss and closed-figure: shop_parts.h (`cells` sets their segments).
TriMesh make_named_surface(const std::string& name, int cells);

/// The names make_named_surface accepts, for loops in tests.
const std::vector<std::string>& named_surfaces();

}  // namespace engine
