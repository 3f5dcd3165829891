#include "engine/plan/contour_levels.h"

#include "common/error.h"
#include "engine/plan/cl_graph.h"
#include "engine/plan/level_loops.h"

namespace engine {
namespace {

constexpr double kFar = 1e3;            // field value of vertices outside the band measured
constexpr double kBandIntervals = 2.2;  // vertices within this of the last level are measured

ContourRow row_of_level_loop(const LevelLoop& loop, std::uint32_t level, const TipProbe& probe, unsigned threads) {
  ContourRow row;
  row.level = level;
  for (const LevelPoint& p : loop.points)
    row.points.push_back({p.cl_mm, p.contact_mm, p.interval_mm, static_cast<std::int64_t>(p.near_vertex)});
  parallel_for(row.points.size(), threads, [&](std::size_t i, unsigned) { redrop(row.points[i], probe); });
  return row;
}

// The signed distance (in intervals, + on the inner side) from the rows [first, end) over the vertices
// within the band around them, found by growing from the vertices their points lie nearest to.
std::vector<double> distance_from_level(const RefinedOffset& refined, const std::vector<ContourRow>& rows,
                                        std::size_t first, const std::vector<char>& inner, double cell_mm) {
  const TriMesh& mesh = refined.offset_mesh;
  CutStepBins bins(cell_mm);
  std::vector<TriMesh::VertexHandle> queue;
  std::vector<char> seen(mesh.n_vertices(), 0);
  for (std::size_t r = first; r < rows.size(); ++r) {
    const auto& pts = rows[r].points;
    for (std::uint32_t i = 0; i < pts.size(); ++i) {
      bins.add({pts[i], pts[(i + 1) % pts.size()], static_cast<std::uint32_t>(r), i, false});
      const auto v = TriMesh::VertexHandle(static_cast<int>(pts[i].vertex));
      if (!seen[v.idx()]) seen[v.idx()] = 1, queue.push_back(v);
    }
  }
  std::vector<double> field(mesh.n_vertices());
  for (const auto v : mesh.vertices()) field[v.idx()] = inner[v.idx()] ? kFar : -kFar;
  for (std::size_t q = 0; q < queue.size(); ++q) {
    const auto v = queue[q];
    const double d = bins.nearest(vertex_point(refined, v), 2).first;
    if (!(d <= kBandIntervals)) continue;
    field[v.idx()] = inner[v.idx()] ? d : -d;
    for (const auto w : mesh.vv_range(v))
      if (!seen[w.idx()]) seen[w.idx()] = 1, queue.push_back(w);
  }
  return field;
}

}  // namespace

std::vector<ContourRow> level_rows(const RefinedOffset& refined, double spacing, const TipProbe& probe, double cell_mm,
                                   unsigned threads, std::size_t* areas) {
  const TriMesh& mesh = refined.offset_mesh;
  const CLGraph graph(mesh);
  *areas = graph.area_count();
  for (const auto& loops : graph.loops_of_area())
    if (loops.empty())
      throw common::InputError(
          "the contour strategy needs a boundary on every connected area (a closed surface "
          "has none): use --strategy spiral");
  std::vector<ContourRow> rows;
  for (const auto& loop : graph.boundary_loops()) {
    ContourRow row;
    for (const VertexId v : loop)
      row.points.push_back(vertex_point(refined, TriMesh::VertexHandle(static_cast<int>(v))));
    rows.push_back(std::move(row));
  }
  std::vector<char> inner(mesh.n_vertices(), 1);
  std::size_t first = 0;
  for (std::uint32_t level = 1; first < rows.size(); ++level) {
    const std::vector<double> field = distance_from_level(refined, rows, first, inner, cell_mm);
    for (const auto v : mesh.vertices())
      if (field[v.idx()] < spacing) inner[v.idx()] = 0;
    first = rows.size();
    for (const LevelLoop& loop : extract_level_loops(mesh, refined.vertex_data, field, spacing, 1))
      rows.push_back(row_of_level_loop(loop, level, probe, threads));
  }
  for (ContourRow& row : rows) row.spurs.resize(row.points.size());
  return rows;
}

}  // namespace engine
