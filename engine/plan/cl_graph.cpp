#include "engine/plan/cl_graph.h"

#include <algorithm>

namespace engine {

CLGraph::CLGraph(const TriMesh& offset_mesh) {
  const std::size_t n = offset_mesh.n_vertices();
  cl_mm_.resize(n);
  offsets_.assign(n + 1, 0);
  on_boundary_.assign(n, 0);
  present_.assign(n, 0);
  for (const auto vh : offset_mesh.vertices()) {  // skips deleted vertices
    const auto& p = offset_mesh.point(vh);
    cl_mm_[vh.idx()] = {p[0], p[1], p[2]};
    present_[vh.idx()] = 1;
    ++present_count_;
  }
  // Rows of the adjacency: count, prefix-sum, fill (each edge once from each end).
  for (const auto eh : offset_mesh.edges()) {
    const auto h = offset_mesh.halfedge_handle(eh, 0);
    ++offsets_[offset_mesh.from_vertex_handle(h).idx() + 1];
    ++offsets_[offset_mesh.to_vertex_handle(h).idx() + 1];
  }
  for (std::size_t v = 0; v < n; ++v) offsets_[v + 1] += offsets_[v];
  neighbours_.resize(offsets_[n]);
  std::vector<std::uint32_t> fill(offsets_.begin(), offsets_.end() - 1);
  for (const auto eh : offset_mesh.edges()) {
    const auto h = offset_mesh.halfedge_handle(eh, 0);
    const auto a = static_cast<VertexId>(offset_mesh.from_vertex_handle(h).idx());
    const auto b = static_cast<VertexId>(offset_mesh.to_vertex_handle(h).idx());
    neighbours_[fill[a]++] = b;
    neighbours_[fill[b]++] = a;
  }
  // Boundary loops: follow boundary halfedges (face-less) with next_halfedge until back at the start.
  std::vector<char> seen(offset_mesh.n_halfedges(), 0);
  for (const auto h0 : offset_mesh.halfedges()) {
    if (!offset_mesh.is_boundary(h0) || seen[h0.idx()] || offset_mesh.status(offset_mesh.edge_handle(h0)).deleted())
      continue;
    std::vector<VertexId> loop;
    auto h = h0;
    while (!seen[h.idx()]) {
      seen[h.idx()] = 1;
      const auto v = static_cast<VertexId>(offset_mesh.from_vertex_handle(h).idx());
      loop.push_back(v);
      on_boundary_[v] = 1;
      h = offset_mesh.next_halfedge_handle(h);
    }
    if (loop.size() >= 2) boundary_loops_.push_back(std::move(loop));
  }
  find_areas();
}

bool CLGraph::adjacent(VertexId a, VertexId b) const {
  return std::find(neighbours_begin(a), neighbours_end(a), b) != neighbours_end(a);
}

void CLGraph::find_areas() {
  constexpr std::uint32_t kNone = ~0u;
  area_.assign(vertex_count(), kNone);
  std::vector<VertexId> stack;
  for (VertexId seed = 0; seed < vertex_count(); ++seed) {
    if (area_[seed] != kNone || !present_[seed]) continue;
    area_[seed] = area_count_;
    stack.push_back(seed);
    while (!stack.empty()) {
      const VertexId v = stack.back();
      stack.pop_back();
      for (auto it = neighbours_begin(v); it != neighbours_end(v); ++it)
        if (area_[*it] == kNone) {
          area_[*it] = area_count_;
          stack.push_back(*it);
        }
    }
    ++area_count_;
  }
  loops_of_area_.assign(area_count_, {});
  for (std::uint32_t k = 0; k < boundary_loops_.size(); ++k)
    loops_of_area_[area_[boundary_loops_[k].front()]].push_back(k);
}

}  // namespace engine
