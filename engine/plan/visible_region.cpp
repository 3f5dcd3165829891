#include "engine/plan/visible_region.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace engine {
namespace {

using P = OpenMesh::Vec3d;

// Height of the triangle (a, b, c) above (x, y) if (x, y) is inside its XY projection.
bool height_at(const P& a, const P& b, const P& c, double x, double y, double& z) {
  const double d = (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]);
  if (std::abs(d) < 1e-14) return false;
  const double u = ((x - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (y - a[1])) / d;
  const double v = ((b[0] - a[0]) * (y - a[1]) - (x - a[0]) * (b[1] - a[1])) / d;
  if (u < -1e-12 || v < -1e-12 || u + v > 1 + 1e-12) return false;
  z = a[2] + u * (b[2] - a[2]) + v * (c[2] - a[2]);
  return true;
}

}  // namespace

VisibleRegion extract_visible_from_top(const TriMesh& design_mesh, double min_normal_z) {
  const std::size_t nf = design_mesh.n_faces();
  std::vector<std::array<P, 3>> tri(nf);
  P lo(1e300, 1e300, 0), hi(-1e300, -1e300, 0);
  for (const auto fh : design_mesh.faces()) {
    int k = 0;
    for (const auto vh : design_mesh.fv_range(fh)) tri[fh.idx()][k++] = design_mesh.point(vh);
    for (const P& p : tri[fh.idx()]) lo.minimize(p), hi.maximize(p);
  }
  // XY bins about as many as faces; each face listed in every bin its bounding box touches.
  const int bins = std::max(1, static_cast<int>(std::sqrt(static_cast<double>(nf))));
  const double bw = std::max((hi[0] - lo[0]) / bins, 1e-9), bh = std::max((hi[1] - lo[1]) / bins, 1e-9);
  auto bin_x = [&](double x) { return std::clamp(static_cast<int>((x - lo[0]) / bw), 0, bins - 1); };
  auto bin_y = [&](double y) { return std::clamp(static_cast<int>((y - lo[1]) / bh), 0, bins - 1); };
  std::vector<std::vector<std::uint32_t>> grid(static_cast<std::size_t>(bins) * bins);
  for (std::uint32_t f = 0; f < nf; ++f) {
    const auto& t = tri[f];
    const int x0 = bin_x(std::min({t[0][0], t[1][0], t[2][0]})), x1 = bin_x(std::max({t[0][0], t[1][0], t[2][0]}));
    const int y0 = bin_y(std::min({t[0][1], t[1][1], t[2][1]})), y1 = bin_y(std::max({t[0][1], t[1][1], t[2][1]}));
    for (int j = y0; j <= y1; ++j)
      for (int i = x0; i <= x1; ++i) grid[static_cast<std::size_t>(j) * bins + i].push_back(f);
  }
  VisibleRegion out;
  std::vector<char> keep(nf, 0);
  for (std::uint32_t f = 0; f < nf; ++f) {
    const auto& t = tri[f];
    const P n = (t[1] - t[0]) % (t[2] - t[0]);
    const double area = 0.5 * n.norm();
    out.area_in_mm2 += area;
    bool visible = area > 0 && n[2] / (2 * area) > min_normal_z;
    const P c = (t[0] + t[1] + t[2]) / 3.0;
    const double eps = 1e-7 * (1 + std::abs(c[2]));
    if (visible)
      for (std::uint32_t g : grid[static_cast<std::size_t>(bin_y(c[1])) * bins + bin_x(c[0])]) {
        double z = 0;
        if (g != f && height_at(tri[g][0], tri[g][1], tri[g][2], c[0], c[1], z) && z > c[2] + eps) {
          visible = false;
          break;
        }
      }
    keep[f] = visible;
    if (!visible) out.area_left_out_mm2 += area, ++out.faces_left_out;
  }
  std::vector<TriMesh::VertexHandle> map(design_mesh.n_vertices());
  for (const auto fh : design_mesh.faces()) {
    if (!keep[fh.idx()]) continue;
    std::array<TriMesh::VertexHandle, 3> v;
    int k = 0;
    for (const auto vh : design_mesh.fv_range(fh)) {
      if (!map[vh.idx()].is_valid()) map[vh.idx()] = out.mesh.add_vertex(design_mesh.point(vh));
      v[k++] = map[vh.idx()];
    }
    out.mesh.add_face(v[0], v[1], v[2]);
  }
  out.mesh.update_normals();
  return out;
}

}  // namespace engine
