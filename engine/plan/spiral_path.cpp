#include "engine/plan/spiral_path.h"

namespace engine {

SpiralToolPath spiral_tool_path(const CLGraph& graph, const SpiralPlan& plan, const PathSettings& settings) {
  PathWriter writer(settings);
  for (const PlannedRow& row : plan.rows) {
    for (std::size_t k = 0; k < row.vertices.size(); ++k) {
      const VertexId v = row.vertices[k];
      const Vec3& cl = graph.cl_mm(v);
      if (k == 0 && (row.entry != RowEntry::EdgeStep || !writer.started())) {
        if (row.entry == RowEntry::CornerEscape)
          writer.retract_and_reenter(cl, v);
        else
          writer.enter_from_safe_height(cl, v);
      } else {
        writer.feed_to_cl(cl, v, k == 0);
      }
    }
  }
  SpiralToolPath out;
  out.path = writer.finish();  // runs the exact-mode guard, which fills the stats
  out.stats = writer.stats();
  return out;
}

}  // namespace engine
