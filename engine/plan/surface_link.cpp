#include "engine/plan/surface_link.h"

#include <algorithm>
#include <limits>
#include <queue>
#include <unordered_map>

namespace engine {

std::vector<VertexId> find_surface_link(const CLGraph& graph, const std::vector<std::uint8_t>& cut, VertexId from,
                                        VertexId to, double max_length_mm) {
  if (from == to || !(max_length_mm > 0)) return {};
  // The reach is a few edges: maps keep the search local instead of touching arrays of the whole mesh.
  std::unordered_map<VertexId, double> best{{from, 0.0}};
  std::unordered_map<VertexId, VertexId> came_from;
  using Entry = std::pair<double, VertexId>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  open.push({0.0, from});
  while (!open.empty()) {
    const auto [d, v] = open.top();
    open.pop();
    if (d > best[v]) continue;  // a stale entry
    if (v == to) break;         // every other vertex queued is cut (the neighbour filter below)
    for (const VertexId* w = graph.neighbours_begin(v); w != graph.neighbours_end(v); ++w) {
      if (!graph.present(*w) || (*w != to && cut[*w] == 0)) continue;
      const double dw = d + distance(graph.cl_mm(v), graph.cl_mm(*w));
      if (dw > max_length_mm) continue;
      const auto it = best.find(*w);
      if (it != best.end() && it->second <= dw) continue;
      best[*w] = dw;
      came_from[*w] = v;
      open.push({dw, *w});
    }
  }
  if (!came_from.contains(to)) return {};
  std::vector<VertexId> chain;
  for (VertexId v = to; v != from; v = came_from.at(v)) chain.push_back(v);
  std::reverse(chain.begin(), chain.end());
  return chain;
}

}  // namespace engine
