#include "engine/plan/next_row.h"

namespace engine {

std::optional<VertexId> start_next_row(SpiralState& state) {
  const auto fp = state.former_point();
  if (!fp) return std::nullopt;
  const auto start = choose_next_vertex(state, *fp, std::nullopt, [](VertexId) { return true; });
  if (!start) return std::nullopt;
  state.mark_used(*start);
  state.set_former_point(*start);
  return start;
}

void extend_row(SpiralState& state, PlannedRow& row) {
  std::optional<VertexId> previous;
  if (row.vertices.size() >= 2) previous = row.vertices[row.vertices.size() - 2];
  for (;;) {
    const VertexId fp = *state.former_point();
    const auto next =
        choose_next_vertex(state, fp, previous, [&state](VertexId c) { return state.touches_former_row(c); });
    if (!next) break;
    state.mark_used(*next);
    state.set_former_point(*next);
    row.vertices.push_back(*next);
    previous = fp;
  }
  state.set_former_row(row.vertices);
}

}  // namespace engine
