#pragma once
// The offset (CL) mesh of Sec. 2.3: every design vertex moved along its angle-weighted normal by the ball
// radius r (the ball centre when the ball touches the surface there), connected with the design's topology.
// Each vertex carries its contact point (the design vertex), curvature radius and required interval.
#include <cstddef>
#include <vector>

#include "engine/geometry/curvature.h"
#include "engine/geometry/path_interval.h"
#include "engine/core/tri_mesh.h"
#include "engine/subdivide/triangle_list.h"

namespace engine {

struct VertexIntervals {
  std::vector<OpenMesh::Vec3d> normals;
  std::vector<double> curvature_radius_mm;        // signed R the interval is judged by (curvature.h), +inf flat
  std::vector<double> interval_mm;                // L(h, r, R) under the chosen model
  std::vector<std::uint8_t> concave_unreachable;  // the most concave radius is within r (the ball cannot fit)
  std::size_t concave_flags = 0;                  // vertices flagged concave_unreachable
};

/// Normals, curvature and interval of every design vertex; `measure` picks the curvature the interval is
/// judged by (principal: the most convex direction, over a patch one flat interval wide, curvature.h; mean:
/// Eq. 1 at each vertex as the paper). Inputs validated by
/// validate_interval_inputs.
VertexIntervals compute_vertex_intervals(const TriMesh& design_mesh, double radius_mm, double scallop_mm,
                                         IntervalModel model, CurvatureMeasure measure = CurvatureMeasure::principal);

/// CL point = vertex + r * normal for every design vertex; triangles in the design's face order. List index i
/// is design vertex i when the design has no deleted elements (then the list has exactly its counts).
TriangleList offset_design_mesh(const TriMesh& design_mesh, const VertexIntervals& intervals, double radius_mm);

}  // namespace engine
