#pragma once
// Row-aligned remeshing of the CL mesh (beyond the paper; exact mode, after remesh.h). The spiral visits every
// vertex, so on an isotropic mesh with edges e its rows zig-zag about 0.8 e apart and the path is about
// 2 x area / L long. Here the mesh is cut along the level sets of the distance from the boundary
// (boundary_distance.h) at ring_spacing intervals, and the vertices between the levels are removed:
//
//     level 2  *---*---*---*---*       every vertex lies on a level (a future row); each band between two
//              |\  |  /|\  |  /|       levels holds only edges across it (<= max_ratio of the interval) and
//     level 1  *-*-*--*-*--*-*-*       along it; the paper's next-row rule (next_row.h) then walks a level
//              | / |\  | / |\  |       at a time, so rows run ring_spacing intervals apart and the path is
//     level 0  *---*---*---*---*  (boundary, the first row)        about area / (ring_spacing L) long.
//
//   STEP 1  distance field T (in intervals); a vertex within snap_fraction of a level is taken to lie on it
//   STEP 2  every triangle sliced along the levels (shared crossing vertices on its edges, bands fanned)
//   STEP 3  each vertex off the levels removed and its star re-triangulated: of all triangulations, the one
//           whose longest new edge is shortest (dynamic programming over the star polygon), if that edge is
//           within max_ratio and no new face turns further than max_normal_change_deg
//   STEP 4  along-level edges shorter than ring_step_ratio merged (the row's steps need not be short)
//
// Input: a fine mesh (edges well under L: the caller coarsens only to about 0.45 L first), or the bands'
// diagonals exceed max_ratio and the vertices stay between levels.
// New vertices are linear interpolations along CL mesh edges (the caller re-drops them: exact mode keeps
// every final CL point a drop-cutter output). Known limits: vertices whose removal every rule refuses stay
// between levels (the planner still visits them once, as a notch in its row); the field is first order where
// fronts from two sides meet, so levels there are up to about a tenth of an interval off; a connected area
// without boundary is left as is. Opt-in (plan --rings): see docs/reference/offset.md.
#include <cstddef>

#include "engine/subdivide/triangle_list.h"

namespace engine {

struct RingAlignOptions {
  double ring_spacing = 0.75;         // intervals between consecutive levels (rows): room for the diagonals
                                      // of a band (0.9 left a fifth of the vertices between levels)
  double snap_fraction = 0.05;        // of ring_spacing: a vertex this close to a level lies on it (it widens
                                      // a band by up to twice this)
  double max_ratio = 0.93;            // of the interval: every edge a re-triangulation or merge leaves
  double ring_step_ratio = 0.5;       // along-level edges shorter than this many intervals are merged
  double max_normal_change_deg = 20;  // no new face turns further (no fold-overs, ridges kept)
  double boundary_tolerance_mm = 0.002;
};

struct RingAlignResult {
  std::size_t vertices_before = 0, vertices_after = 0;
  std::size_t levels = 0;          // highest level index + 1
  std::size_t crossings = 0;       // vertices added on edges by slicing
  std::size_t off_level_left = 0;  // vertices no rule let onto a level
  std::size_t faces_refused = 0;   // re-triangulation faces OpenMesh refused (a hole; 0 expected)
};

/// Aligns `list` (manifold; else left unchanged with an all-zero result) to the levels; renumbers it.
RingAlignResult align_to_boundary_rings(TriangleList& list, const RingAlignOptions& options);

}  // namespace engine
