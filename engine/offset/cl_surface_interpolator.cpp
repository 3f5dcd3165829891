#include "engine/offset/cl_surface_interpolator.h"

#include <algorithm>
#include <cmath>

#include "engine/geometry/xy_barycentric.h"

namespace engine {
namespace {

LargeArray<TriangleBox> cl_boxes(const TriangleList& list) {
  LargeArray<TriangleBox> boxes;
  boxes.reserve(list.triangles.size());
  for (const auto& tri : list.triangles)
    boxes.push_back(
        box_of(to_vec3(list.cl_points[tri[0]]), to_vec3(list.cl_points[tri[1]]), to_vec3(list.cl_points[tri[2]])));
  return boxes;
}

}  // namespace

ClSurfaceInterpolator::ClSurfaceInterpolator(const TriangleList& list)
    : list_(list), boxes_(cl_boxes(list)), bins_(TriangleBins::of_boxes(boxes_, 0)) {}

std::optional<SurfaceSample> ClSurfaceInterpolator::sample(double x_mm, double y_mm) const {
  constexpr double kInside = 1e-12;
  for (const std::uint32_t index : bins_.candidates(x_mm, y_mm)) {
    const TriangleBox& box = boxes_[index];
    if (x_mm < box.x_min || x_mm > box.x_max || y_mm < box.y_min || y_mm > box.y_max) continue;
    const auto& corners = list_.triangles[index];
    const auto w = xy_barycentric(to_vec3(list_.cl_points[corners[0]]), to_vec3(list_.cl_points[corners[1]]),
                                  to_vec3(list_.cl_points[corners[2]]), x_mm, y_mm, 1e-300);
    if (!w) continue;
    const double l1 = w->l1, l2 = w->l2;
    if (l1 < -kInside || l2 < -kInside || l1 + l2 > 1 + kInside) continue;
    const double l0 = 1 - l1 - l2;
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
