#include "engine/subdivide/coarsen.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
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
    double min_x = INFINITY, min_y = INFINITY;
    for (const auto v : mesh.vertices()) {
      min_x = std::min(min_x, mesh.point(v)[0]);
      min_y = std::min(min_y, mesh.point(v)[1]);
    }
    tile_of_.resize(mesh.n_vertices());
    std::uint32_t columns = 0, rows = 0;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> cell(mesh.n_vertices());
    for (const auto v : mesh.vertices()) {
      const auto column = static_cast<std::uint32_t>(std::floor((mesh.point(v)[0] - min_x) / tile_mm + shift));
      const auto row = static_cast<std::uint32_t>(std::floor((mesh.point(v)[1] - min_y) / tile_mm + shift));
      cell[static_cast<std::size_t>(v.idx())] = {column, row};
      columns = std::max(columns, column + 1);
      rows = std::max(rows, row + 1);
    }
    for (std::size_t i = 0; i < cell.size(); ++i) tile_of_[i] = cell[i].second * columns + cell[i].first;
    for (int colour = 0; colour < 4; ++colour) {
      for (std::uint32_t row = colour / 2; row < rows; row += 2)
        for (std::uint32_t column = colour % 2; column < columns; column += 2)
          colours_[colour].push_back(row * columns + column);
    }
    edges_.resize(static_cast<std::size_t>(columns) * rows);
    for (const auto edge : mesh.edges()) {
      const auto a = mesh.from_vertex_handle(mesh.halfedge_handle(edge, 0));
      const auto b = mesh.to_vertex_handle(mesh.halfedge_handle(edge, 0));
      const std::uint32_t tile = tile_of_[static_cast<std::size_t>(a.idx())];
      if (tile == tile_of_[static_cast<std::size_t>(b.idx())]) edges_[tile].push_back(edge);
    }
  }

  const std::vector<std::uint32_t>& colour(int c) const { return colours_[c]; }
  const std::vector<TriMesh::EdgeHandle>& edges_of(std::uint32_t tile) const { return edges_[tile]; }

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
  std::vector<std::vector<TriMesh::EdgeHandle>> edges_;
};

// Collapses `edge` one way or the other, whichever `attempt(halfedge)` does first; true if it did.
template <class Attempt>
bool collapse_either_way(const TriMesh& mesh, TriMesh::EdgeHandle edge, Attempt&& attempt) {
  if (mesh.status(edge).deleted()) return false;
  return attempt(mesh.halfedge_handle(edge, 0)) || attempt(mesh.halfedge_handle(edge, 1));
}

// One pass over `edges` in their order, as the rules allow; returns the collapses. The edges a collapse
// deletes leave the list (no collapse makes an edge).
std::size_t serial_pass(TriMesh& mesh, EdgeCollapser& collapser, std::vector<TriMesh::EdgeHandle>& edges) {
  std::erase_if(edges, [&](TriMesh::EdgeHandle edge) { return mesh.status(edge).deleted(); });
  const auto attempt = [&](TriMesh::HalfedgeHandle h) { return collapser.try_collapse(h); };
  std::size_t collapsed = 0;
  for (const auto edge : edges) collapsed += collapse_either_way(mesh, edge, attempt);
  return collapsed;
}

// The same pass tile by tile: the four colours one after another, the tiles of a colour on the task pool,
// each in its edges' index order; collapses whose ring leaves the tile wait for a later pass.
std::size_t tiled_pass(TriMesh& mesh, EdgeCollapser& collapser, const TileGrid& grid) {
  std::size_t collapsed = 0;
  for (int colour = 0; colour < 4; ++colour) {
    const std::vector<std::uint32_t>& tiles = grid.colour(colour);
    std::vector<std::size_t> count(tiles.size(), 0);
    common::parallel_for(
        tiles.size(),
        [&](std::size_t k, unsigned) {
          const auto inside = [&](TriMesh::VertexHandle v, TriMesh::VertexHandle u) {
            return grid.ring_inside(mesh, v, u, tiles[k]);
          };
          const auto attempt = [&](TriMesh::HalfedgeHandle h) { return collapser.try_collapse_where(h, inside); };
          for (const auto edge : grid.edges_of(tiles[k])) count[k] += collapse_either_way(mesh, edge, attempt);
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
