#pragma once
// Coarsening of a dense offset mesh (beyond the paper): a scan or a fine CAD export has edges far shorter than
// the interval L, and a path through every vertex would run rows far closer than needed. Edges are collapsed
// greedily, v into u, under the rules of EdgeCollapser (edge_collapse.h): no vertex moves, so it needs no
// drop-cutter and runs first, on the paper positions. Passes repeat until one collapses nothing. Result: edges
// mostly between ~0.5 L and target_ratio L: a collapse roughly doubles its neighbours' edges, so edges already
// near L / 2 stay (remesh.h takes exact-mode meshes further).
//
// The first pass, where nearly every collapse happens, runs on every core: the part is cut into XY tiles 16
// intervals wide, coloured like a chessboard of four colours so that tiles of one colour never touch,
//
//     0 1 0 1      the tiles of colour 0 collapse at the same time, then those of 1, 2, 3; a collapse
//     2 3 2 3      whose ring leaves its tile is left for later. The grid is then shifted by half a tile
//     0 1 0 1      (its seams now inside tiles) and the pass repeated; whole passes in edge order finish.
//
// Tiles depend on the mesh alone, each is worked in its edges' order, and a collapse inside a tile reads and
// writes only that tile's elements, so the result is the same on any number of threads.
#include <cstddef>

#include "engine/subdivide/triangle_list.h"

namespace engine {

struct CoarsenOptions {
  double short_edge_ratio = 0.5;
  double target_ratio = 0.9;  // margin below 1 for later exact re-drops
  double max_normal_change_deg = 20;
  double boundary_tolerance_mm = 0.002;
  int max_passes = 8;
};

struct CoarsenResult {
  std::size_t vertices_removed = 0;
  int passes = 0;
};

/// Coarsens `list` in place (vertices renumbered, triangle order kept for the survivors). A list OpenMesh
/// cannot take as a manifold mesh is left as it is (0 removed). `same_topology`, when given, is a mesh whose
/// vertex i and face j are the list's (a copy of the design mesh the list was offset from): its points are
/// replaced by the list's and it is coarsened in place (left in an unspecified state), instead of rebuilding
/// the connectivity face by face, which is several times slower.
CoarsenResult coarsen_offset(TriangleList& list, const CoarsenOptions& options, TriMesh* same_topology = nullptr);

}  // namespace engine
