#pragma once
// The following rows (paper Sec. 3, second row and every row after it):
//   1. start: an unused vertex joined to the Former Point by one edge; it becomes used and the Former Point;
//   2. step: an edge whose one end is the Former Point and whose other end is unused and joined to a vertex of
//      the Former Row through one edge; that end becomes used and the Former Point;
//   3. repeat 2 until no such edge exists; the new row replaces the Former Row.
//
//     Former Row:   o----o----o----o----o----o
//                    \  / \  / \  / \  / \  /        each new vertex (*) is one edge from the Former Point
//     new row:   FP-->*----*----*----*----*          and one edge from some vertex of the Former Row
//
// Consecutive CL positions are therefore joined by offset-mesh edges (every step and every row spacing is an
// edge of the refined mesh, hence within the interval).
#include <optional>

#include "engine/plan/spiral_state.h"

namespace engine {

/// Step 1: picks the start of the next row among the unused neighbours of the Former Point, marks it used and
/// makes it the Former Point. Returns nothing when the Former Point is trapped (no unused neighbour).
std::optional<VertexId> start_next_row(SpiralState& state);

/// Steps 2-3: appends to `row` (which holds its start) while a qualifying edge exists, then sets the Former
/// Row to the finished row.
void extend_row(SpiralState& state, PlannedRow& row);

}  // namespace engine
