#pragma once
// The offset (CL) mesh of Sec. 2.3: every design vertex moved along its angle-weighted normal by the ball
// radius r (the ball centre when the ball touches the surface there), connected with the design's topology.
// Each vertex carries its contact point (the design vertex), curvature radius and required interval.
#include <cstddef>
#include <vector>

#include "engine/geometry/path_interval.h"
#include "engine/mesh/tri_mesh.h"
#include "engine/subdivide/triangle_list.h"

namespace engine {

struct VertexIntervals {
  std::vector<OpenMesh::Vec3d> normals;
  std::vector<double> curvature_radius_mm;  // signed R, +inf flat
  std::vector<double> interval_mm;          // L(h, r, R) under the chosen model
  std::vector<std::uint8_t> concave_unreachable;
  std::size_t concave_flags = 0;            // vertices with R < 0 and |R| <= r
};

/// Normals, curvature and interval of every design vertex. Inputs validated by validate_interval_inputs.
VertexIntervals compute_vertex_intervals(const TriMesh& design_mesh, double radius_mm, double scallop_mm,
                                         IntervalModel model);

/// CL point = vertex + r * normal for every design vertex; triangles in the design's face order. List index i
/// is design vertex i when the design has no deleted elements (then the list has exactly its counts).
TriangleList offset_design_mesh(const TriMesh& design_mesh, const VertexIntervals& intervals, double radius_mm);

}  // namespace engine
