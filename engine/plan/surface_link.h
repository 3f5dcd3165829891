#pragma once
// Surface links: a corner escape joined by feeding over the finished surface instead of the paper's retract.
//
//   trapped Former Point a                    new row start b (found by the corner escape, Sec. 3)
//        a ---- u ---- v ---- b               a, u, v: offset vertices already cut; every step an offset
//   (the retract would be: up to the safe      edge, so the ball stays on the exact CL surface and the gouge
//    height, across, plunge down at the        guard checks every segment like any feed move
//    plunge feed)
//
// A link is taken only when it is no longer than `max_length_mm`; the planner of the rows is unchanged (every
// vertex is still the start of exactly one visit in its row), the link only revisits cut vertices.
#include <cstdint>
#include <vector>

#include "engine/plan/cl_graph.h"

namespace engine {

/// The shortest chain of offset edges from `from` to `to` whose inner vertices all have cut[v] != 0, as the
/// vertices after `from` up to and including `to`; empty when there is none within `max_length_mm` (CL
/// distance) or from == to. Dijkstra bounded by the length, so it touches only the vertices within reach.
std::vector<VertexId> find_surface_link(const CLGraph& graph, const std::vector<std::uint8_t>& cut, VertexId from,
                                        VertexId to, double max_length_mm);

}  // namespace engine
