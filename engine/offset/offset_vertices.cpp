#include "engine/offset/offset_vertices.h"

#include "common/parallel_for.h"
#include "common/phase_clock.h"
#include "engine/core/face_vertices.h"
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
  // Deleted vertices (a loader that dropped some without garbage collection) are skipped: the live ones take
  // consecutive list indices, in order, through this map.
  const bool has_status = design_mesh.has_vertex_status();
  std::vector<std::uint32_t> list_index(n, 0);
  common::parallel_compact(
      n,
      [&](std::size_t i) {
        return !has_status || !design_mesh.status(TriMesh::VertexHandle(static_cast<int>(i))).deleted();
      },
      [&](std::size_t live) {
        list.cl_points.resize(live);
        list.contacts.resize(live);
        list.interval_mm.resize(live);
        list.curvature_radius_mm.resize(live);
        list.concave_unreachable.resize(live);
      },
      [&](std::size_t i, std::size_t k) {
        list_index[i] = static_cast<std::uint32_t>(k);
        const OpenMesh::Vec3d point = design_mesh.point(TriMesh::VertexHandle(static_cast<int>(i)));
        list.cl_points[k] = point + radius_mm * intervals.normals[i];
        list.contacts[k] = point;
        list.interval_mm[k] = intervals.interval_mm[i];
        list.curvature_radius_mm[k] = intervals.curvature_radius_mm[i];
        list.concave_unreachable[k] = intervals.concave_unreachable[i] != 0 ? 1 : 0;
      });
  // The live triangles in face order, on their list indices.
  const LargeBuffer<FaceVertices> faces = face_vertices(design_mesh);
  common::parallel_compact(
      faces.size(), [&](std::size_t f) { return faces[f].live; },
      [&](std::size_t count) { list.triangles.resize(count); },
      [&](std::size_t f, std::size_t slot) {
        const int* c = faces[f].corner;
        list.triangles[slot] = {list_index[static_cast<std::size_t>(c[0])], list_index[static_cast<std::size_t>(c[1])],
                                list_index[static_cast<std::size_t>(c[2])]};
      });
  return list;
}

}  // namespace engine
