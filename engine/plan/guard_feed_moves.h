#pragma once
// Exact mode's gouge guard over a finished tool path, in parallel: every feed move is checked (and refined)
// independently of the others, so the moves are shared out over the task pool and the drop points spliced in.
//
//   moves:  ... F(a) F(b) F(c) ...   each feed move on its own: refine_segment(prev end, end)
//   result: ... F(a) f f F(b) F(c) f F(d) ...   (f = inserted drop points, cl_index -1)
#include "engine/plan/gouge_guard.h"
#include "engine/toolpath/tool_path.h"

namespace engine {

struct GuardedMovesStats {
  std::size_t inserted_points = 0;
  double max_gouge_found_mm = 0;  // deepest dip past half the tolerance, before refinement (0: none)
};

/// Refines every feed move of `path` with refine_segment; a resume mark on a refined move moves to its first
/// inserted point (re-entry before the whole step). The result does not depend on the thread count.
GuardedMovesStats guard_feed_moves(ToolPath& path, const TipProbe& probe, const GougeGuardOptions& options);

}  // namespace engine
