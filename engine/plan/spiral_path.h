#pragma once
// The spiral's rows as tool-tip moves: the first row enters from the safe height, edge-step rows continue
// cutting, corner-escape and new-area rows retract and re-enter (PathWriter); with settings.surface_links a
// corner escape feeds over cut vertices to its row instead where a short chain reaches it (surface_link.h).
// Every move that ends at an offset vertex carries that vertex's index in Move::cl_index.
#include "engine/plan/cl_graph.h"
#include "engine/plan/path_writer.h"
#include "engine/plan/spiral_planner.h"

namespace engine {

struct SpiralToolPath {
  ToolPath path;
  PathStats stats;
};

/// Writes `plan` (rows over `graph`) as moves with `settings`. Throws InputError for a safe height that does
/// not clear the part.
SpiralToolPath spiral_tool_path(const CLGraph& graph, const SpiralPlan& plan, const PathSettings& settings);

}  // namespace engine
