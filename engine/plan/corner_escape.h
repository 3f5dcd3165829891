#pragma once
// Corner escape (paper Sec. 3, Fig. 7-8): the Former Point is trapped (every vertex joined to it by one edge
// is used) while unused vertices remain.
//   Former Row   := the used ends of every edge with one used and one unused end;
//   Present Row  := the unused ends of those edges;
//   start        := a Present Row vertex "in a corner" (at most one unused neighbour left), else the Present
//                   Row vertex nearest to the Former Point; it becomes used and the Former Point.
// The planner then joins the previous row's last CL position to the start through two extra CL positions at
// the safe height (retract, re-enter) and grows the row by the ordinary rule.
//
//        used used used used            x = trapped Former Point
//        used  x   used  o  o           o = unused; the o's touching used vertices are the Present Row
//        used used used  o  o
#include <optional>

#include "engine/plan/spiral_state.h"

namespace engine {

/// Finds the new Former Row and start as above, marks the start used and makes it the Former Point.
/// Returns nothing when no edge joins a used and an unused vertex (the connected area is finished).
/// Cost: a scan of the unused vertices and their edges.
std::optional<VertexId> corner_escape(SpiralState& state);

}  // namespace engine
