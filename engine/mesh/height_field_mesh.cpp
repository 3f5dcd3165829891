#include "engine/mesh/height_field_mesh.h"

#include "engine/mesh/shop_parts.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

namespace engine {
namespace {

constexpr double kSphereRadiusMm = 80;

double sphere_cap(double x, double y, double radius) {
  const double rr = radius * radius - x * x - y * y;
  return std::sqrt(std::max(rr, 0.0)) - radius;  // 0 at the apex, negative towards the rim
}

// A part with a flat floor, a steep-sided boss, a gentle ridge and a dimple: the paper's "face-like" mix of
// steep and flat areas without overhangs.
double face_like(double x, double y) {
  const double boss = 18 * std::exp(-((x + 15) * (x + 15) + (y - 5) * (y - 5)) / (2 * 9.0 * 9.0));
  const double ridge = 8 * std::exp(-((x - 20) * (x - 20)) / (2 * 12.0 * 12.0)) * (1 - y * y / 5000.0);
  const double dimple = -4 * std::exp(-((x - 20) * (x - 20) + (y + 25) * (y + 25)) / (2 * 6.0 * 6.0));
  return boss + ridge + dimple;
}

}  // namespace

TriMesh make_height_field_mesh(const HeightFunction& height, const GridSpec& grid, const CellFilter& keep) {
  if (grid.cells_x < 1 || grid.cells_y < 1) throw std::invalid_argument("grid needs at least one cell");
  const int nx = grid.cells_x + 1, ny = grid.cells_y + 1;
  const double dx = (grid.x_max_mm - grid.x_min_mm) / grid.cells_x;
  const double dy = (grid.y_max_mm - grid.y_min_mm) / grid.cells_y;
  std::mt19937 rng(grid.seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);

  auto cell_kept = [&](int i, int j) {
    return !keep || keep(grid.x_min_mm + (i + 0.5) * dx, grid.y_min_mm + (j + 0.5) * dy);
  };
  std::vector<char> used(static_cast<std::size_t>(nx) * ny, 0);
  for (int j = 0; j < grid.cells_y; ++j)
    for (int i = 0; i < grid.cells_x; ++i)
      if (cell_kept(i, j))
        for (int c : {j * nx + i, j * nx + i + 1, (j + 1) * nx + i, (j + 1) * nx + i + 1}) used[c] = 1;

  TriMesh mesh;
  std::vector<TriMesh::VertexHandle> handles(used.size());
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      double x = grid.x_min_mm + i * dx, y = grid.y_min_mm + j * dy;
      const bool interior = i > 0 && j > 0 && i < nx - 1 && j < ny - 1;
      const double jx = unit(rng), jy = unit(rng);  // drawn for every vertex so results do not depend on keep
      if (interior && grid.jitter > 0) {
        x += grid.jitter * dx * jx;
        y += grid.jitter * dy * jy;
      }
      if (used[j * nx + i]) handles[j * nx + i] = mesh.add_vertex(TriMesh::Point(x, y, height(x, y)));
    }
  }
  for (int j = 0; j < grid.cells_y; ++j) {
    for (int i = 0; i < grid.cells_x; ++i) {
      if (!cell_kept(i, j)) continue;
      const auto a = handles[j * nx + i], b = handles[j * nx + i + 1];
      const auto c = handles[(j + 1) * nx + i], d = handles[(j + 1) * nx + i + 1];
      mesh.add_face(a, b, d);  // counter-clockwise seen from +Z
      mesh.add_face(a, d, c);
    }
  }
  mesh.update_normals();
  return mesh;
}

const std::vector<std::string>& named_surfaces() {
  static const std::vector<std::string> names = {"dome", "bowl",     "saddle",       "two-areas",  "holed",
                                                 "face", "jittered", "long-thin",    "steep-bowl", "dumbbell",
                                                 "scan", "cad-boss", "closed-figure"};
  return names;
}

TriMesh make_named_surface(const std::string& name, int cells) {
  GridSpec grid;
  grid.cells_x = grid.cells_y = cells;
  const auto dome = [](double x, double y) { return sphere_cap(x, y, kSphereRadiusMm); };
  if (name == "dome") return make_height_field_mesh(dome, grid);
  if (name == "bowl")
    return make_height_field_mesh([](double x, double y) { return -sphere_cap(x, y, kSphereRadiusMm); }, grid);
  if (name == "saddle")
    return make_height_field_mesh([](double x, double y) { return (x * x - y * y) / (2 * kSphereRadiusMm); }, grid);
  if (name == "two-areas") return make_height_field_mesh(dome, grid, [](double x, double) { return std::abs(x) > 10; });
  if (name == "holed")
    return make_height_field_mesh(dome, grid, [](double x, double y) { return x * x + y * y > 15.0 * 15.0; });
  if (name == "face") return make_height_field_mesh(face_like, grid);
  if (name == "jittered") {
    grid.jitter = 0.3;
    return make_height_field_mesh(dome, grid);
  }
  if (name == "steep-bowl") {
    // A sphere's inside, radius 45 mm, cut at 44 mm from its axis: walls up to 78 degrees steep.
    constexpr double kBowlMm = 45, kRimMm = 44;
    return make_height_field_mesh([](double x, double y) { return -sphere_cap(x, y, kBowlMm) - kBowlMm; }, grid,
                                  [](double x, double y) { return x * x + y * y < kRimMm * kRimMm; });
  }
  if (name == "dumbbell") {
    // Two round islands 44 mm across joined by a neck 10 mm wide: the levels from the outline split in two.
    return make_height_field_mesh(dome, grid, [](double x, double y) {
      return (x + 25) * (x + 25) + y * y < 22.0 * 22.0 || (x - 25) * (x - 25) + y * y < 22.0 * 22.0 ||
             (std::abs(y) < 5 && std::abs(x) < 25);
    });
  }
  if (name == "scan") {
    // The dome as a scanner gives it: irregular triangles and 0.01 mm of noise on every height.
    grid.jitter = 0.3;
    return make_height_field_mesh(
        [dome](double x, double y) {
          const double noise = std::sin(x * 12.9898 + y * 78.233) * 43758.5453;
          return dome(x, y) + 0.01 * (2 * (noise - std::floor(noise)) - 1);
        },
        grid);
  }
  if (name == "cad-boss") return make_cad_boss_mesh(std::max(16, cells / 4 * 4));
  if (name == "closed-figure") return make_closed_figure_mesh(std::max(8, cells));
  if (name == "long-thin") {
    grid.cells_x = 4;
    grid.cells_y = cells * 8;
    return make_height_field_mesh(dome, grid);
  }
  throw std::invalid_argument("unknown surface '" + name + "'");
}

}  // namespace engine
