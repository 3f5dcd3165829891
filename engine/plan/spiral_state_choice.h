#pragma once
// Template body of choose_next_vertex (declared and documented in spiral_state.h).
#include <limits>

namespace engine {

template <class Qualifies>
std::optional<VertexId> choose_next_vertex(const SpiralState& state, VertexId former_point,
                                           std::optional<VertexId> previous, Qualifies qualifies) {
  const CLGraph& g = state.graph();
  const Vec3 at = g.cl_mm(former_point);
  Vec3 heading{};
  if (previous) {
    heading = at - g.cl_mm(*previous);
    const double n = heading.norm();
    if (n > 0) heading = heading * (1.0 / n);
  }
  std::optional<VertexId> best;
  std::uint32_t best_unused = std::numeric_limits<std::uint32_t>::max();
  double best_straightness = -2;
  for (auto it = g.neighbours_begin(former_point); it != g.neighbours_end(former_point); ++it) {
    const VertexId c = *it;
    if (state.used(c) || !qualifies(c)) continue;
    const Vec3 step = g.cl_mm(c) - at;
    const double len = step.norm();
    const double straightness = len > 0 ? step.dot(heading) / len : 0;
    const std::uint32_t unused = state.unused_neighbours(c);
    if (unused < best_unused || (unused == best_unused && straightness > best_straightness)) {
      best = c;
      best_unused = unused;
      best_straightness = straightness;
    }
  }
  return best;
}

}  // namespace engine
