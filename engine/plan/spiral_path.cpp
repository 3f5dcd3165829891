#include "engine/plan/spiral_path.h"

#include "engine/plan/surface_link.h"

namespace engine {
namespace {

// With surface links on: the chain over cut vertices from the current vertex to `start`, if one is short
// enough to be worth more than the retract (PathWriter::link_length_limit_mm); empty otherwise.
std::vector<VertexId> surface_link_to(const CLGraph& graph, const std::vector<std::uint8_t>& cut,
                                      const PathWriter& writer, std::int64_t at, VertexId start,
                                      const PathSettings& settings) {
  if (!settings.surface_links || at < 0) return {};
  const double limit_mm = writer.link_length_limit_mm(graph.cl_mm(start));
  return find_surface_link(graph, cut, static_cast<VertexId>(at), start, limit_mm);
}

}  // namespace

SpiralToolPath spiral_tool_path(const CLGraph& graph, const SpiralPlan& plan, const PathSettings& settings) {
  PathWriter writer(settings);
  std::vector<std::uint8_t> cut(graph.vertex_count(), 0);
  std::int64_t at = -1;  // the vertex the tool is at
  for (const PlannedRow& row : plan.rows) {
    for (std::size_t k = 0; k < row.vertices.size(); ++k) {
      const VertexId v = row.vertices[k];
      const Vec3& cl = graph.cl_mm(v);
      if (k == 0 && (row.entry != RowEntry::EdgeStep || !writer.started())) {
        const auto link = row.entry == RowEntry::CornerEscape ? surface_link_to(graph, cut, writer, at, v, settings)
                                                              : std::vector<VertexId>{};
        if (!link.empty()) {
          std::vector<Vec3> points;
          std::vector<std::int64_t> indices;
          for (const VertexId u : link) points.push_back(graph.cl_mm(u)), indices.push_back(u);
          writer.link_over_surface(points, indices);
        } else if (row.entry == RowEntry::CornerEscape) {
          writer.retract_and_reenter(cl, v);
        } else {
          writer.enter_from_safe_height(cl, v);
        }
      } else {
        writer.feed_to_cl(cl, v, k == 0);
      }
      cut[v] = 1;
      at = v;
    }
  }
  SpiralToolPath out;
  out.path = writer.finish();  // runs the exact-mode guard, which fills the stats
  out.stats = writer.stats();
  return out;
}

}  // namespace engine
