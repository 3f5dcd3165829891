#include "engine/mesh/shop_parts.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace engine {
namespace {

constexpr double kPlateHalfXMm = 50, kPlateHalfYMm = 40;
constexpr double kBossFootRadiusMm = 20, kBossHeightMm = 15, kBossDraftDegrees = 10;
constexpr double kFigureHalfHeightMm = 30, kFigureRadiusMm = 25;

}  // namespace

TriMesh make_cad_boss_mesh(int segments) {
  if (segments < 8 || segments % 4 != 0) throw std::invalid_argument("cad-boss: segments must be a multiple of 4");
  TriMesh mesh;
  const double top_radius = kBossFootRadiusMm - kBossHeightMm * std::tan(kBossDraftDegrees * std::numbers::pi / 180);
  std::vector<TriMesh::VertexHandle> foot, top;
  for (int i = 0; i < segments; ++i) {
    const double a = 2 * std::numbers::pi * i / segments;
    foot.push_back(mesh.add_vertex({kBossFootRadiusMm * std::cos(a), kBossFootRadiusMm * std::sin(a), 0}));
    top.push_back(mesh.add_vertex({top_radius * std::cos(a), top_radius * std::sin(a), kBossHeightMm}));
  }
  // Corners counter-clockwise from (+x, +y); corner q fans the foot arc from angle q x 90 to (q + 1) x 90
  // degrees, and the plate edge between corners q - 1 and q closes on the foot point at q x 90 degrees.
  const double cx[4] = {kPlateHalfXMm, -kPlateHalfXMm, -kPlateHalfXMm, kPlateHalfXMm};
  const double cy[4] = {kPlateHalfYMm, kPlateHalfYMm, -kPlateHalfYMm, -kPlateHalfYMm};
  TriMesh::VertexHandle corner[4];
  for (int q = 0; q < 4; ++q) corner[q] = mesh.add_vertex({cx[q], cy[q], 0});
  const int quarter = segments / 4;
  for (int q = 0; q < 4; ++q) {
    for (int i = q * quarter; i < (q + 1) * quarter; ++i) mesh.add_face(corner[q], foot[(i + 1) % segments], foot[i]);
    mesh.add_face(corner[(q + 3) % 4], corner[q], foot[q * quarter]);
  }
  for (int i = 0; i < segments; ++i) {
    const int j = (i + 1) % segments;
    mesh.add_face(foot[i], foot[j], top[j]);
    mesh.add_face(foot[i], top[j], top[i]);
  }
  const auto centre = mesh.add_vertex({0, 0, kBossHeightMm});
  for (int i = 0; i < segments; ++i) mesh.add_face(centre, top[i], top[(i + 1) % segments]);
  mesh.update_normals();
  return mesh;
}

TriMesh make_closed_figure_mesh(int segments) {
  if (segments < 8) throw std::invalid_argument("closed-figure: at least 8 segments");
  TriMesh mesh;
  const int rings = segments / 2;
  const auto bottom = mesh.add_vertex({0, 0, 0});
  std::vector<std::vector<TriMesh::VertexHandle>> ring(rings - 1);
  for (int k = 1; k < rings; ++k) {
    const double polar = std::numbers::pi * k / rings;  // from the bottom pole
    const double z = kFigureHalfHeightMm * (1 - std::cos(polar)), rho = kFigureRadiusMm * std::sin(polar);
    for (int i = 0; i < segments; ++i) {
      const double a = 2 * std::numbers::pi * i / segments;
      ring[k - 1].push_back(mesh.add_vertex({rho * std::cos(a), rho * std::sin(a), z}));
    }
  }
  const auto top = mesh.add_vertex({0, 0, 2 * kFigureHalfHeightMm});
  // Faces outwards: seen from outside, counter-clockwise.
  for (int i = 0; i < segments; ++i) mesh.add_face(bottom, ring[0][(i + 1) % segments], ring[0][i]);
  for (int k = 0; k + 1 < rings - 1; ++k)
    for (int i = 0; i < segments; ++i) {
      const int j = (i + 1) % segments;
      mesh.add_face(ring[k][i], ring[k][j], ring[k + 1][j]);
      mesh.add_face(ring[k][i], ring[k + 1][j], ring[k + 1][i]);
    }
  for (int i = 0; i < segments; ++i) mesh.add_face(top, ring.back()[i], ring.back()[(i + 1) % segments]);
  mesh.update_normals();
  return mesh;
}

}  // namespace engine
