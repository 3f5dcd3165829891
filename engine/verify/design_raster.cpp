#include "engine/verify/design_raster.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/error.h"

namespace engine {

MeshBounds mesh_bounds(const TriMesh& design_mesh) {
  if (design_mesh.n_faces() == 0) throw common::InputError("the design mesh has no triangles");
  MeshBounds b;
  b.x_min_mm = b.y_min_mm = b.z_min_mm = std::numeric_limits<double>::infinity();
  b.x_max_mm = b.y_max_mm = b.z_max_mm = -std::numeric_limits<double>::infinity();
  for (const auto v : design_mesh.vertices()) {
    const auto& p = design_mesh.point(v);
    b.x_min_mm = std::min(b.x_min_mm, p[0]);
    b.x_max_mm = std::max(b.x_max_mm, p[0]);
    b.y_min_mm = std::min(b.y_min_mm, p[1]);
    b.y_max_mm = std::max(b.y_max_mm, p[1]);
    b.z_min_mm = std::min(b.z_min_mm, p[2]);
    b.z_max_mm = std::max(b.z_max_mm, p[2]);
  }
  return b;
}

std::vector<double> rasterise_design(const TriMesh& design_mesh, const ZMapGrid& grid,
                                     std::vector<float>* top_normal_z) {
  std::vector<double> top(grid.cell_count(), std::numeric_limits<double>::quiet_NaN());
  if (top_normal_z != nullptr) top_normal_z->assign(grid.cell_count(), std::numeric_limits<float>::quiet_NaN());
  for (const auto f : design_mesh.faces()) {
    OpenMesh::Vec3d p[3];
    int n = 0;
    for (const auto v : design_mesh.fv_range(f)) {
      if (n < 3) p[n] = design_mesh.point(v);
      ++n;
    }
    if (n != 3) continue;
    // Barycentric coordinates from the signed XY area (twice).
    const double area = (p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) - (p[2][0] - p[0][0]) * (p[1][1] - p[0][1]);
    if (std::abs(area) < 1e-14) continue;
    int i0 = 0, i1 = 0, j0 = 0, j1 = 0;
    const double x_lo = std::min({p[0][0], p[1][0], p[2][0]}), x_hi = std::max({p[0][0], p[1][0], p[2][0]});
    const double y_lo = std::min({p[0][1], p[1][1], p[2][1]}), y_hi = std::max({p[0][1], p[1][1], p[2][1]});
    if (!grid.columns_within(x_lo, x_hi, i0, i1) || !grid.rows_within(y_lo, y_hi, j0, j1)) continue;
    const OpenMesh::Vec3d normal = OpenMesh::cross(p[1] - p[0], p[2] - p[0]);
    const auto normal_z = static_cast<float>(std::abs(normal[2]) / normal.norm());
    const double eps = -1e-9;
    for (int j = j0; j <= j1; ++j) {
      const double y = grid.y_mm(j);
      for (int i = i0; i <= i1; ++i) {
        const double x = grid.x_mm(i);
        const double w1 = ((x - p[0][0]) * (p[2][1] - p[0][1]) - (p[2][0] - p[0][0]) * (y - p[0][1])) / area;
        const double w2 = ((p[1][0] - p[0][0]) * (y - p[0][1]) - (x - p[0][0]) * (p[1][1] - p[0][1])) / area;
        const double w0 = 1 - w1 - w2;
        if (w0 < eps || w1 < eps || w2 < eps) continue;
        const double z = w0 * p[0][2] + w1 * p[1][2] + w2 * p[2][2];
        const std::size_t k = grid.index(i, j);
        double& t = top[k];
        if (std::isnan(t) || z > t) {
          t = z;
          if (top_normal_z != nullptr) (*top_normal_z)[k] = normal_z;
        }
      }
    }
  }
  return top;
}

}  // namespace engine
