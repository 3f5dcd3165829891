#include "engine/plan/spiral_state.h"

namespace engine {

SpiralState::SpiralState(const CLGraph& graph)
    : graph_(graph),
      used_(graph.vertex_count(), 0),
      unused_neighbours_(graph.vertex_count()),
      position_in_unused_list_(graph.vertex_count()),
      unused_in_area_(graph.area_count(), 0),
      former_mark_(graph.vertex_count(), 0) {
  unused_list_.reserve(graph.present_count());
  for (VertexId v = 0; v < graph.vertex_count(); ++v) {
    unused_neighbours_[v] = graph.degree(v);
    if (!graph.present(v)) {
      used_[v] = 1;  // a deleted vertex is no CL position: never a candidate
      continue;
    }
    position_in_unused_list_[v] = static_cast<std::uint32_t>(unused_list_.size());
    unused_list_.push_back(v);
    ++unused_in_area_[graph.area_of(v)];
  }
}

void SpiralState::mark_used(VertexId v) {
  if (used_[v]) return;
  used_[v] = 1;
  for (auto it = graph_.neighbours_begin(v); it != graph_.neighbours_end(v); ++it) --unused_neighbours_[*it];
  // Swap-remove from the unused list so the corner-escape scan only visits what is left.
  const std::uint32_t at = position_in_unused_list_[v];
  const VertexId last = unused_list_.back();
  unused_list_[at] = last;
  position_in_unused_list_[last] = at;
  unused_list_.pop_back();
  --unused_in_area_[graph_.area_of(v)];
}

void SpiralState::set_former_row(const std::vector<VertexId>& row) {
  ++former_generation_;
  for (VertexId v : row) former_mark_[v] = former_generation_;
}

bool SpiralState::touches_former_row(VertexId v) const {
  for (auto it = graph_.neighbours_begin(v); it != graph_.neighbours_end(v); ++it)
    if (in_former_row(*it)) return true;
  return false;
}

}  // namespace engine
