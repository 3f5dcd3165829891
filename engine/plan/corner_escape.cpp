#include "engine/plan/corner_escape.h"

#include <limits>

namespace engine {

std::optional<VertexId> corner_escape(SpiralState& state) {
  const CLGraph& g = state.graph();
  const auto fp = state.former_point();
  const Vec3 at = fp ? g.cl_mm(*fp) : Vec3{};
  std::vector<VertexId> former_row;
  std::optional<VertexId> nearest, nearest_corner;
  double nearest_d2 = std::numeric_limits<double>::max(), corner_d2 = nearest_d2;
  // The edge scan runs over unused vertices only: an edge with one used and one unused end is found from its
  // unused end (the Present Row member); its used ends join the Former Row.
  for (const VertexId w : state.unused_list()) {
    if (state.unused_neighbours(w) == g.degree(w)) continue;  // no used neighbour: not in the Present Row
    for (auto it = g.neighbours_begin(w); it != g.neighbours_end(w); ++it)
      if (state.used(*it)) former_row.push_back(*it);
    const Vec3 d = g.cl_mm(w) - at;
    const double d2 = d.dot(d);
    if (d2 < nearest_d2) nearest_d2 = d2, nearest = w;
    if (state.unused_neighbours(w) <= 1 && d2 < corner_d2) corner_d2 = d2, nearest_corner = w;
  }
  if (!nearest) return std::nullopt;
  const VertexId start = nearest_corner ? *nearest_corner : *nearest;
  state.set_former_row(former_row);
  state.mark_used(start);
  state.set_former_point(start);
  return start;
}

}  // namespace engine
