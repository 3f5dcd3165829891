#pragma once
// Level loops: the closed curves along which a field over the CL mesh (the distance from the boundary, in
// intervals) takes the values spacing, 2 spacing, ...: the rows of the contour strategy (contour_planner.h).
// Marching triangles: every face whose corners straddle a value holds one segment of that level, between the
// points where the value crosses two of its edges (linear along the edge); segments sharing an edge point
// chain into loops.
//
//          above (field >= value)
//            *
//           / \          the segment runs from the crossing on the edge that climbs (below -> above, in the
//        --x---x-->      face's counter-clockwise order) to the one that descends, so the higher field lies
//         /     \        on its right, as the interior lies on the right of a boundary loop (CLGraph).
//        *-------*
//          below
//
// Points carry their CL point, contact and interval interpolated along the edge; callers re-drop the CL
// point in exact mode. Known limits: a boundary edge never crosses (its ends lie at 0), so every level is a
// set of closed loops; faces with a corner of infinite field (an area without boundary) are skipped.
#include <cstdint>
#include <vector>

#include "engine/core/vec3.h"
#include "engine/core/tri_mesh.h"
#include "engine/offset/refine_offset.h"

namespace engine {

struct LevelPoint {
  Vec3 cl_mm;                 // ball centre, linear along the edge
  Vec3 contact_mm;            // contact point, linear along the edge
  double interval_mm = 0;     // the smaller interval of the edge's ends
  std::uint32_t near_vertex;  // the edge end nearer the point
};

struct LevelLoop {
  std::uint32_t level = 0;         // value = level x spacing
  std::vector<LevelPoint> points;  // closed: the last point joins the first
};

/// Loops of `field` (one value per vertex of `cl_mesh`, `data` parallel) at the multiples 1 .. max_level of
/// `spacing` (> 0) up to the field's largest finite value; ordered by level. Points closer together than
/// 1e-6 mm are merged.
std::vector<LevelLoop> extract_level_loops(const TriMesh& cl_mesh, const std::vector<OffsetVertexData>& data,
                                           const std::vector<double>& field, double spacing,
                                           std::uint32_t max_level = UINT32_MAX);

}  // namespace engine
