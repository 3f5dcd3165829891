#pragma once
// Local Loop subdivision of the offset mesh (seed Sec. 2.3, Fig. 4), in generations over the triangle list:
//
//   1. The list is scanned from the start; every edge that is long (edge_is_long) gets one odd vertex.
//   2. Each triangle with long edges is removed and its pieces are appended at the END of the list:
//        one long edge  -> 2 triangles        c            (with its neighbour across the edge, also split:
//        two long edges -> 3 triangles       / \             Fig. 4a 2 -> 4, 4b 3 -> 7, 4c 4 -> 10 triangles)
//        three          -> 4 (Loop 1-to-4)  m2--m1
//                                           / \ / \  (a b c)
//                                          a---m0--b
//   3. Even vertices (every corner of a split triangle: a, b, c, d of Fig. 5b) are updated once by Eq. 6.
//   Generations repeat, the appended triangles being checked after the older ones, until no edge is long.
// Odd and even positions of a generation are computed from the positions at its start, so when every edge is
// long one generation IS uniform Loop subdivision (tested against OpenMesh's LoopT). The seed applies the
// same splits one triangle at a time; doing them per generation gives the same triangle counts per case and
// makes the result independent of the list order.
//
// Weights. Odd vertex on interior edge ab with opposite vertices c, d: 3/8 (a + b) + 1/8 (c + d) -- the
// STANDARD Loop rule; the seed's Eq. 5 as printed reads 1/8 (a + b) + 3/8 (c + d), the other way round, which
// would pull O off the edge towards c and d. Boundary edge: midpoint. Interior even vertex of valence n:
// (1 - n beta) v + beta sum(ring), beta = (5/8 - (3/8 + cos(2 pi / n) / 4)^2) / n (Eq. 6). Boundary even
// vertex: 3/4 v + 1/8 (v_left + v_right). Vertices on a non-manifold ring stay where they are.
// The same weights move the contact points, so CL and CC stay paired.
// Interval of a new vertex: the smaller of its two parents' intervals (with that parent's curvature radius);
// not recomputed from the refined surface, so it never grows.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "engine/subdivide/triangle_list.h"

namespace engine {

using LongEdgeTest = std::function<bool(std::uint32_t a, std::uint32_t b)>;

struct LocalLoopOptions {
  std::size_t vertex_limit = 5000000;  // InputError when a generation would pass it
  std::size_t max_generations = 200;   // a second guard against non-termination (InputError)
  bool update_even_vertices = true;    // Eq. 6; false leaves existing vertices where they are
  bool midpoint_odd_vertices = false;  // odd vertex at the edge's midpoint instead of Eq. 5 (exact mode: the
                                       // vertex is dropped right after, and on slivers Loop's 1/8 c + 1/8 d
                                       // would put it beside its edge in XY, folding the mesh)
};

struct LocalLoopResult {
  std::size_t generations = 0;  // generations that split at least one edge
  std::size_t vertices_added = 0;
};

/// One generation with the given long-edge test; returns the number of odd vertices added (0: nothing long).
/// Sets moved[v] = 1 for every vertex created or moved (moved may be null; it is resized as needed).
std::size_t local_loop_generation(TriangleList& list, const LongEdgeTest& is_long, const LocalLoopOptions& options,
                                  std::vector<std::uint8_t>* moved);

/// Generations with edge_is_long until no edge is long. Throws InputError naming the vertex limit when
/// the refinement would need more vertices than options.vertex_limit.
LocalLoopResult local_loop_subdivide(TriangleList& list, const LocalLoopOptions& options,
                                     std::vector<std::uint8_t>* moved);

}  // namespace engine
