#include "engine/offset/cl_surface_interpolator.h"

#include <algorithm>
#include <cmath>

#include "engine/geometry/xy_barycentric.h"

namespace engine {
namespace {

std::vector<DropTriangle> cl_triangles(const TriangleList& list) {
  std::vector<DropTriangle> triangles;
  triangles.reserve(list.triangles.size());
  auto at = [&](std::uint32_t v) { return Vec3{list.cl_points[v][0], list.cl_points[v][1], list.cl_points[v][2]}; };
  for (std::size_t t = 0; t < list.triangles.size(); ++t) {
    const auto& tri = list.triangles[t];
    triangles.push_back(make_drop_triangle(at(tri[0]), at(tri[1]), at(tri[2]), static_cast<std::int64_t>(t)));
  }
  return triangles;
}

}  // namespace

ClSurfaceInterpolator::ClSurfaceInterpolator(const TriangleList& list)
    : list_(list), triangles_(cl_triangles(list)), bins_(triangles_, 0) {}

std::optional<SurfaceSample> ClSurfaceInterpolator::sample(double x_mm, double y_mm) const {
  constexpr double kInside = 1e-12;
  for (const std::uint32_t index : bins_.candidates(x_mm, y_mm)) {
    const DropTriangle& t = triangles_[index];
    if (x_mm < t.x_min || x_mm > t.x_max || y_mm < t.y_min || y_mm > t.y_max) continue;
    const Vec3 a = t.v[0], b = t.v[1], c = t.v[2];
    const auto w = xy_barycentric(a, b, c, x_mm, y_mm, 1e-300);
    if (!w) continue;
    const double l1 = w->l1, l2 = w->l2;
    if (l1 < -kInside || l2 < -kInside || l1 + l2 > 1 + kInside) continue;
    const double l0 = 1 - l1 - l2;
    const auto& corners = list_.triangles[static_cast<std::size_t>(t.face)];
    SurfaceSample s;
    s.cl_point = l0 * list_.cl_points[corners[0]] + l1 * list_.cl_points[corners[1]] + l2 * list_.cl_points[corners[2]];
    s.cl_point[0] = x_mm;  // exactly where asked, not off by the rounding of the weights
    s.cl_point[1] = y_mm;
    s.contact = l0 * list_.contacts[corners[0]] + l1 * list_.contacts[corners[1]] + l2 * list_.contacts[corners[2]];
    s.interval_mm = list_.interval_mm[corners[0]];
    s.curvature_radius_mm = list_.curvature_radius_mm[corners[0]];
    for (const std::uint32_t v : corners) {
      if (list_.interval_mm[v] < s.interval_mm) {
        s.interval_mm = list_.interval_mm[v];
        s.curvature_radius_mm = list_.curvature_radius_mm[v];
      }
      s.concave_unreachable = s.concave_unreachable || list_.concave_unreachable[v] != 0;
    }
    return s;
  }
  return std::nullopt;
}

}  // namespace engine
