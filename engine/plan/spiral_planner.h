#pragma once
// Spiral planner (paper Sec. 3): orders every vertex of the refined offset mesh into rows, each vertex used
// exactly once, so the ball centre walks the offset mesh edge by edge.
//
//   area A: +-------------------------+   row 1 = boundary loop of the area (boundary_row.h)
//           | +---------------------+ |   row k+1 = unused vertices one edge from the Former Point and one
//           | | +-----------------+ | |             edge from row k (next_row.h), entered by one edge step
//           | | |   ...  x trapped  | |   trapped Former Point x: corner escape (corner_escape.h): new
//           | | +-----------------+ | |             Former Row + start, joined by retract / re-entry
//           | +---------------------+ |
//           +-------------------------+   area finished (no used-unused edge left): next area's boundary,
//   area B: +-------+                     nearest first, entered from the safe height
//           +-------+
//
//   loop: if Former Point has an unused neighbour -> start_next_row + extend_row          (EdgeStep)
//         else if corner_escape finds a start     -> extend_row                           (CornerEscape)
//         else if unused vertices remain          -> boundary row of the nearest new area (FromSafeHeight)
//         else done.
#include <vector>

#include "engine/plan/cl_graph.h"
#include "engine/plan/spiral_state.h"

namespace engine {

struct SpiralPlan {
  std::vector<PlannedRow> rows;
  std::size_t corner_escapes = 0;  // rows entered by a corner escape
  std::size_t areas = 0;           // connected areas started from the safe height
};

/// Plans the rows over all of `graph`. Every vertex appears in exactly one row. Linear in the mesh size plus
/// one scan of the remaining unused vertices per corner escape.
SpiralPlan plan_spiral_rows(const CLGraph& graph);

}  // namespace engine
