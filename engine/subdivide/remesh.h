#pragma once
// Remeshing of the exact CL surface towards the interval (beyond the paper). Coarsening (coarsen.h) only
// collapses and leaves edges near L / 2 where the input already had them; a path through every vertex of such a
// mesh is about 2 x area / L long. This is isotropic remeshing (Botsch and Kobbelt 2004) with the interval as
// the target and the exact drop-cutter as the surface, so edges end up between about 0.6 L and L (median about 0.7 L):
//
//   repeat until a pass splits and collapses fewer than 0.5 % of the vertices (at least 3, at most max_passes):
//     split    edges over split_ratio (they exceed L): new vertex sampled at the XY midpoint
//     collapse edges under collapse_ratio, under EdgeCollapser's rules with ring edges <= max_ratio
//     flip     interior edges towards valence 6 (4 on the boundary), if the new edge stays <= max_ratio and
//              neither new face turns by more than max_normal_change_deg (no flip across a ridge)
//     relax    interior vertices a step towards their ring's centroid in the tangent plane, re-sampled on
//              the surface; kept only if no ring edge gets worse than max_ratio and no face folds
//
// Every vertex is a sample of the SurfaceSampler or an unmoved input vertex (for the planner: a linear stand-in
// of the exact CL mesh, after which the offset stage re-drops every vertex; see refine_offset.cpp). Boundary vertices
// never move (splits and boundary collapses keep the outline within boundary_tolerance_mm). Known limits: edges left
// over split_ratio where a sample fails (no contact) are left to the caller's local subdivision.
#include <cstddef>
#include <functional>
#include <optional>

#include "engine/subdivide/triangle_list.h"

namespace engine {

struct SurfaceSample {
  OpenMesh::Vec3d cl_point;
  OpenMesh::Vec3d contact;
  double interval_mm = 0;
  double curvature_radius_mm = 0;
  bool concave_unreachable = false;
};

/// The CL surface at (x, y), or nothing where the ball touches nothing. Must be safe to call from several threads at
/// once.
using SurfaceSampler = std::function<std::optional<SurfaceSample>(double x_mm, double y_mm)>;

struct RemeshOptions {
  double split_ratio = 1.0;
  double collapse_ratio = 0.7;
  double max_ratio = 0.93;  // below 1: where the rows pass a triangle only at its corners, its centre
                            // (0.58 side away) keeps more than h; 0.93 held the Table 1 surfaces'
                            // worst spots within their allowance where 1.0 did not
  double max_normal_change_deg = 20;
  double boundary_tolerance_mm = 0.002;
  double relax_step = 0.5;  // fraction of the way to the tangential centroid
  int max_passes = 12;
  std::size_t vertex_limit = 5000000;  // InputError when splits would pass it
};

struct RemeshResult {
  std::size_t vertices_before = 0, vertices_after = 0;
  std::size_t splits = 0, collapses = 0, flips = 0, moves = 0;
  int passes = 0;
};

/// Remeshes `list` in place (renumbered; the mesh must be manifold, else it is left as it is and the result is
/// all zeros). Every vertex of the result is a sampler output or an unmoved input vertex.
RemeshResult remesh_towards_interval(TriangleList& list, const SurfaceSampler& sampler, const RemeshOptions& options);

}  // namespace engine
