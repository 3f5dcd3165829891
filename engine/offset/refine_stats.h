#pragma once
// The statistics record of the refine stage: edge length over required interval, intervals, memory.
#include "engine/offset/refine_offset.h"
#include "engine/subdivide/triangle_list.h"

namespace engine {

/// Fills offset_vertices/edges/triangles, max/p99/median edge_over_interval (contact distance over the smaller
/// interval, edges below the CL floor counted apart as contact_jump_edges), min_interval_mm, long_edges_left.
void fill_edge_stats(const TriangleList& list, const TriMesh& offset_mesh, RefineStats* stats);

/// Peak resident memory of this process so far (VmHWM), MiB; 0 where /proc is unavailable.
double peak_memory_mb();

}  // namespace engine
