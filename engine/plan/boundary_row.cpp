#include "engine/plan/boundary_row.h"

namespace engine {

PlannedRow plan_boundary_row(SpiralState& state, const std::vector<VertexId>& loop, std::size_t start) {
  PlannedRow row;
  row.boundary = true;
  row.entry = RowEntry::FromSafeHeight;
  const std::size_t n = loop.size();
  // Sub-step 1: the boundary edge (loop[start], loop[start + 1]).
  for (std::size_t k = 0; k < 2 && k < n; ++k) {
    const VertexId v = loop[(start + k) % n];
    state.mark_used(v);
    row.vertices.push_back(v);
  }
  // Sub-steps 2-3: from the Former Point along the next boundary edge while its far end is unused.
  for (std::size_t k = 2; k < n; ++k) {
    const VertexId v = loop[(start + k) % n];
    if (state.used(v)) break;
    state.mark_used(v);
    row.vertices.push_back(v);
  }
  state.set_former_row(row.vertices);
  state.set_former_point(row.vertices.back());
  return row;
}

PlannedRow plan_point_row(SpiralState& state, VertexId start) {
  PlannedRow row;
  row.entry = RowEntry::FromSafeHeight;
  state.mark_used(start);
  row.vertices.push_back(start);
  state.set_former_row(row.vertices);
  state.set_former_point(start);
  return row;
}

}  // namespace engine
