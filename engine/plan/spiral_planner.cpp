#include "engine/plan/spiral_planner.h"

#include <limits>

#include "engine/plan/boundary_row.h"
#include "engine/plan/corner_escape.h"
#include "engine/plan/next_row.h"

namespace engine {
namespace {

// The first row of an untouched area: the boundary loop (the longest, the outline, when it has holes) entered
// at its vertex nearest to `from`; an area without boundary starts at its vertex nearest to `from`.
PlannedRow start_new_area(SpiralState& state, const Vec3& from) {
  const CLGraph& g = state.graph();
  double best_d2 = std::numeric_limits<double>::max();
  std::uint32_t best_loop = ~0u;
  std::size_t best_start = 0;
  for (std::uint32_t a = 0; a < g.area_count(); ++a) {
    if (state.unused_in_area(a) == 0 || g.loops_of_area()[a].empty()) continue;
    std::uint32_t outline = g.loops_of_area()[a].front();
    for (std::uint32_t k : g.loops_of_area()[a])
      if (g.boundary_loops()[k].size() > g.boundary_loops()[outline].size()) outline = k;
    const auto& loop = g.boundary_loops()[outline];
    for (std::size_t i = 0; i < loop.size(); ++i) {
      const Vec3 d = g.cl_mm(loop[i]) - from;
      if (d.dot(d) < best_d2) best_d2 = d.dot(d), best_loop = outline, best_start = i;
    }
  }
  if (best_loop != ~0u) return plan_boundary_row(state, g.boundary_loops()[best_loop], best_start);
  VertexId nearest = state.unused_list().front();
  for (VertexId v : state.unused_list()) {
    const Vec3 d = g.cl_mm(v) - from;
    if (d.dot(d) < best_d2) best_d2 = d.dot(d), nearest = v;
  }
  return plan_point_row(state, nearest);
}

}  // namespace

SpiralPlan plan_spiral_rows(const CLGraph& graph) {
  SpiralPlan plan;
  SpiralState state(graph);
  bool area_open = false;
  while (state.unused_left() > 0) {
    if (!area_open) {
      const Vec3 from = state.former_point() ? graph.cl_mm(*state.former_point()) : Vec3{};
      plan.rows.push_back(start_new_area(state, from));
      ++plan.areas;
      area_open = true;
      continue;
    }
    PlannedRow row;
    if (const auto start = start_next_row(state)) {
      row.entry = RowEntry::EdgeStep;
      row.vertices.push_back(*start);
    } else if (const auto escape = corner_escape(state)) {
      row.entry = RowEntry::CornerEscape;
      row.vertices.push_back(*escape);
      ++plan.corner_escapes;
    } else {
      area_open = false;  // no edge joins used and unused vertices: this area is finished
      continue;
    }
    extend_row(state, row);
    plan.rows.push_back(std::move(row));
  }
  return plan;
}

}  // namespace engine
