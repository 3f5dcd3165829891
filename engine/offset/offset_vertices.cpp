#include "engine/offset/offset_vertices.h"

#include "common/phase_clock.h"
#include "engine/geometry/curvature.h"
#include "engine/geometry/vertex_normals.h"

#include <limits>

namespace engine {

VertexIntervals compute_vertex_intervals(const TriMesh& design_mesh, double radius_mm, double scallop_mm,
                                         IntervalModel model, CurvatureMeasure measure) {
  validate_interval_inputs(radius_mm, scallop_mm);
  VertexIntervals result;
  common::PhaseClock clock("intervals");
  result.normals = angle_weighted_normals(design_mesh);
  clock.lap("normals");
  // Interval radius: the most convex direction (principal) or Eq. 1's mean; the ball's fit in a hollow: the
  // most concave direction (the mean of a saddle-like hollow hides a groove narrower than the ball). The mean
  // is both at once.
  std::vector<PrincipalCurvatures> curvature;
  if (measure == CurvatureMeasure::mean) {
    for (const double h : mean_curvature_per_mm(design_mesh, result.normals)) curvature.push_back({h, h});
  } else {
    // Judged over one flat interval: the width between two passes, across which the scallop forms.
    const double flat_interval =
        path_interval_mm(radius_mm, scallop_mm, std::numeric_limits<double>::infinity(), model);
    curvature = principal_curvatures_per_mm(design_mesh, result.normals, flat_interval);
  }
  clock.lap("curvature");
  const std::size_t n = design_mesh.n_vertices();
  result.curvature_radius_mm.resize(n);
  result.interval_mm.resize(n);
  result.concave_unreachable.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double radius = curvature_radius_mm(curvature[i].most_convex_per_mm);
    result.curvature_radius_mm[i] = radius;
    result.interval_mm[i] = path_interval_mm(radius_mm, scallop_mm, radius, model);
    const double fit_radius = curvature_radius_mm(curvature[i].most_concave_per_mm);
    result.concave_unreachable[i] = ball_fits_concave(radius_mm, fit_radius) ? 0 : 1;
    result.concave_flags += result.concave_unreachable[i];
  }
  clock.lap("path intervals");
  return result;
}

TriangleList offset_design_mesh(const TriMesh& design_mesh, const VertexIntervals& intervals, double radius_mm) {
  TriangleList list;
  const std::size_t n = design_mesh.n_vertices();
  list.cl_points.reserve(n);
  list.contacts.reserve(n);
  list.interval_mm.reserve(n);
  list.curvature_radius_mm.reserve(n);
  list.concave_unreachable.reserve(n);
  // Deleted vertices (a loader that dropped some without garbage collection) are skipped: list indices are
  // then renumbered through this map.
  std::vector<std::uint32_t> list_index(n, 0);
  for (const auto vertex : design_mesh.vertices()) {
    const std::size_t i = static_cast<std::size_t>(vertex.idx());
    const OpenMesh::Vec3d point = design_mesh.point(vertex);
    list_index[i] = list.add_vertex(point + radius_mm * intervals.normals[i], point, intervals.interval_mm[i],
                                    intervals.curvature_radius_mm[i], intervals.concave_unreachable[i] != 0);
  }
  list.triangles.reserve(design_mesh.n_faces());
  for (const auto face : design_mesh.faces()) {
    std::array<std::uint32_t, 3> triangle{};
    int count = 0;
    for (const auto vertex : design_mesh.fv_range(face)) {
      if (count < 3) triangle[count] = list_index[static_cast<std::size_t>(vertex.idx())];
      ++count;
    }
    if (count == 3) list.triangles.push_back(triangle);
  }
  return list;
}

}  // namespace engine
