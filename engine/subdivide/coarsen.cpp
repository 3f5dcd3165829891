#include "engine/subdivide/coarsen.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "common/parallel_for.h"
#include "common/phase_clock.h"
#include "engine/subdivide/edge_collapse.h"

namespace engine {
namespace {

// Tiles of the parallel pass, in intervals: wide enough that the band a tile cannot collapse (vertices whose
// ring reaches another tile, about one grown edge deep) is a small share of it.
constexpr double kTileIntervals = 16;

// The vertices in square XY tiles of a fixed size (from the mesh, never from the thread count), the grid
// shifted by `shift` tiles. Tiles of one colour (the parity of their column and row) never touch.
class TileGrid {
 public:
  TileGrid(const TriMesh& mesh, double tile_mm, double shift) {
    const std::size_t nv = mesh.n_vertices(), ne = mesh.n_edges();
    const auto point = [&](std::size_t v) { return mesh.point(TriMesh::VertexHandle(static_cast<int>(v))); };
    // Vertices collapsed away by an earlier pass take no part (tile 0, never read).
    const auto live = [&](std::size_t v) {
      return !mesh.has_vertex_status() || !mesh.status(TriMesh::VertexHandle(static_cast<int>(v))).deleted();
    };
    struct alignas(64) Low {  // each worker's least x and y (a minimum: any split)
      double x = INFINITY, y = INFINITY;
    };
    std::vector<Low> low(common::worker_slots());
    common::parallel_for(nv, [&](std::size_t v, unsigned worker) {
      if (!live(v)) return;
      low[worker].x = std::min(low[worker].x, point(v)[0]);
      low[worker].y = std::min(low[worker].y, point(v)[1]);
    });
    double min_x = INFINITY, min_y = INFINITY;
    for (const Low& l : low) min_x = std::min(min_x, l.x), min_y = std::min(min_y, l.y);
    std::vector<std::pair<std::uint32_t, std::uint32_t>> cell(nv, {0, 0});
    struct alignas(64) Size {
      std::uint32_t columns = 0, rows = 0;
    };
    std::vector<Size> size(common::worker_slots());
    common::parallel_for(nv, [&](std::size_t v, unsigned worker) {
      if (!live(v)) return;
      const auto column = static_cast<std::uint32_t>(std::floor((point(v)[0] - min_x) / tile_mm + shift));
      const auto row = static_cast<std::uint32_t>(std::floor((point(v)[1] - min_y) / tile_mm + shift));
      cell[v] = {column, row};
      size[worker].columns = std::max(size[worker].columns, column + 1);
      size[worker].rows = std::max(size[worker].rows, row + 1);
    });
    std::uint32_t columns = 0, rows = 0;
    for (const Size& z : size) columns = std::max(columns, z.columns), rows = std::max(rows, z.rows);
    tile_of_.resize(nv);
    common::parallel_for(nv, [&](std::size_t v, unsigned) { tile_of_[v] = cell[v].second * columns + cell[v].first; });
    for (int colour = 0; colour < 4; ++colour) {
      for (std::uint32_t row = colour / 2; row < rows; row += 2)
        for (std::uint32_t column = colour % 2; column < columns; column += 2)
          colours_[colour].push_back(row * columns + column);
    }
    // Each tile's edges (both ends inside it) in index order: the tiles found on every core, then filed.
    const std::uint32_t tiles = columns * rows, none = tiles;
    std::vector<std::uint32_t> tile_of_edge(ne);
    common::parallel_for(ne, [&](std::size_t e, unsigned) {
      const auto h = mesh.halfedge_handle(TriMesh::EdgeHandle(static_cast<int>(e)), 0);
      const std::uint32_t tile = tile_of_[static_cast<std::size_t>(mesh.from_vertex_handle(h).idx())];
      const bool kept = !mesh.has_edge_status() || !mesh.status(TriMesh::EdgeHandle(static_cast<int>(e))).deleted();
      tile_of_edge[e] =
          kept && tile == tile_of_[static_cast<std::size_t>(mesh.to_vertex_handle(h).idx())] ? tile : none;
    });
    start_.assign(tiles + 1, 0);
    for (const std::uint32_t t : tile_of_edge)
      if (t != none) ++start_[t + 1];
    for (std::uint32_t t = 0; t < tiles; ++t) start_[t + 1] += start_[t];
    edges_.resize(start_[tiles]);
    std::vector<std::size_t> fill(start_.begin(), start_.end() - 1);
    for (std::size_t e = 0; e < ne; ++e)
      if (tile_of_edge[e] != none) edges_[fill[tile_of_edge[e]]++] = TriMesh::EdgeHandle(static_cast<int>(e));
  }

  const std::vector<std::uint32_t>& colour(int c) const { return colours_[c]; }
  std::span<const TriMesh::EdgeHandle> edges_of(std::uint32_t tile) const {
    return {edges_.data() + start_[tile], edges_.data() + start_[tile + 1]};
  }

  /// True when v, u and every neighbour of both lie in `tile`: a collapse of (v, u) reads and writes only
  /// elements of the tile, so tiles of one colour can collapse at the same time.
  bool ring_inside(const TriMesh& mesh, TriMesh::VertexHandle v, TriMesh::VertexHandle u, std::uint32_t tile) const {
    for (const auto end : {v, u})
      for (const auto w : mesh.vv_range(end))
        if (tile_of_[static_cast<std::size_t>(w.idx())] != tile) return false;
    return true;
  }

 private:
  std::vector<std::uint32_t> tile_of_;
  std::vector<std::uint32_t> colours_[4];
  std::vector<std::size_t> start_;  // tile t's edges are edges_[start_[t], start_[t + 1])
  std::vector<TriMesh::EdgeHandle> edges_;
};

// Collapses `edge` one way or the other, whichever `attempt(halfedge)` does first; true if it did.
template <class Attempt>
bool collapse_either_way(const TriMesh& mesh, TriMesh::EdgeHandle edge, Attempt&& attempt) {
  if (mesh.status(edge).deleted()) return false;
  return attempt(mesh.halfedge_handle(edge, 0)) || attempt(mesh.halfedge_handle(edge, 1));
}

// One pass over `edges` in their order, as the rules allow; returns the collapses. The edges a collapse
// deletes leave the list (no collapse makes an edge). The length test of every edge is taken first on every
// core: during the pass it can change only for an edge with an end some collapse landed on (the edge
// re-pointed there, or that end's interval lowered), so an edge short at neither time is passed over at once.
// The pass collapses exactly what asking every edge in turn would.
std::size_t serial_pass(TriMesh& mesh, EdgeCollapser& collapser, std::vector<TriMesh::EdgeHandle>& edges) {
  std::erase_if(edges, [&](TriMesh::EdgeHandle edge) { return mesh.status(edge).deleted(); });
  std::vector<std::uint8_t> short_at_start(edges.size());
  common::parallel_for(edges.size(), [&](std::size_t k, unsigned) {
    short_at_start[k] =
        collapser.is_short(mesh.halfedge_handle(edges[k], 0)) || collapser.is_short(mesh.halfedge_handle(edges[k], 1));
  });
  std::vector<std::uint8_t> landed(mesh.n_vertices(), 0);
  const auto attempt = [&](TriMesh::HalfedgeHandle h) {
    const auto u = static_cast<std::size_t>(mesh.to_vertex_handle(h).idx());
    if (!collapser.try_collapse(h)) return false;
    landed[u] = 1;
    return true;
  };
  std::size_t collapsed = 0;
  for (std::size_t k = 0; k < edges.size(); ++k) {
    if (!short_at_start[k]) {
      const auto h = mesh.halfedge_handle(edges[k], 0);
      if (!landed[static_cast<std::size_t>(mesh.from_vertex_handle(h).idx())] &&
          !landed[static_cast<std::size_t>(mesh.to_vertex_handle(h).idx())])
        continue;
    }
    collapsed += collapse_either_way(mesh, edges[k], attempt);
  }
  return collapsed;
}

// The same pass tile by tile: the four colours one after another, the tiles of a colour on the task pool,
// each in its edges' index order; collapses whose ring leaves the tile wait for a later pass. Tiles of one
// colour do not touch, so the order they are taken in changes nothing: the workers take them largest first
// from one queue, which keeps a large edge tile from being left to one worker at the end.
std::size_t tiled_pass(TriMesh& mesh, EdgeCollapser& collapser, const TileGrid& grid) {
  std::size_t collapsed = 0;
  for (int colour = 0; colour < 4; ++colour) {
    std::vector<std::uint32_t> tiles = grid.colour(colour);
    std::stable_sort(tiles.begin(), tiles.end(), [&](std::uint32_t a, std::uint32_t b) {
      return grid.edges_of(a).size() > grid.edges_of(b).size();
    });
    std::vector<std::size_t> count(tiles.size(), 0);
    std::atomic<std::size_t> next{0};
    common::parallel_for(
        common::worker_slots(),
        [&](std::size_t, unsigned) {
          for (std::size_t k = next++; k < tiles.size(); k = next++) {
            const auto inside = [&](TriMesh::VertexHandle v, TriMesh::VertexHandle u) {
              return grid.ring_inside(mesh, v, u, tiles[k]);
            };
            const auto attempt = [&](TriMesh::HalfedgeHandle h) { return collapser.try_collapse_where(h, inside); };
            for (const auto edge : grid.edges_of(tiles[k])) count[k] += collapse_either_way(mesh, edge, attempt);
          }
        },
        1);
    for (const std::size_t c : count) collapsed += c;
  }
  return collapsed;
}

}  // namespace

CoarsenResult coarsen_offset(TriangleList& list, const CoarsenOptions& options, TriMesh* same_topology) {
  CoarsenResult result;
  common::PhaseClock clock("coarsen");
  TriMesh built;
  const bool reuse = same_topology != nullptr && same_topology->n_vertices() == list.vertex_count() &&
                     same_topology->n_faces() == list.triangles.size();
  TriMesh& mesh = reuse ? *same_topology : built;
  if (reuse) {
    common::parallel_for(mesh.n_vertices(), [&](std::size_t v, unsigned) {
      mesh.set_point(TriMesh::VertexHandle(static_cast<int>(v)), list.cl_points[v]);
    });
  } else if (build_tri_mesh(list, &mesh) > 0) {
    return result;
  }
  clock.lap("mesh");
  const CollapseRules rules{options.short_edge_ratio, options.target_ratio, options.max_normal_change_deg,
                            options.boundary_tolerance_mm};
  EdgeCollapser collapser(mesh, list, rules);
  // Pass 1 tile by tile, on a grid and on the grid shifted by half a tile (the first one's seams inside the
  // second one's tiles); then whole passes in order for what the seams' crossings left.
  double max_interval = 0;
  for (const double interval : list.interval_mm) max_interval = std::max(max_interval, interval);
  std::size_t collapsed = 0;
  if (max_interval > 0 && std::isfinite(max_interval)) {
    for (const double shift : {0.0, 0.5})
      collapsed += tiled_pass(mesh, collapser, TileGrid(mesh, kTileIntervals * max_interval, shift));
  }
  clock.lap("tiled passes");
  std::vector<TriMesh::EdgeHandle> edges(mesh.edges_begin(), mesh.edges_end());
  result.passes = 1;
  collapsed += serial_pass(mesh, collapser, edges);
  while (collapsed > 0 && result.passes < options.max_passes) {
    ++result.passes;
    collapsed = serial_pass(mesh, collapser, edges);
  }
  clock.lap("whole passes");
  result.vertices_removed = rebuild_list(mesh, list);
  clock.lap("list");
  return result;
}

}  // namespace engine
