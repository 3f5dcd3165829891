#include "engine/plan/contour_levels.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include <spdlog/fmt/fmt.h>

#include "common/error.h"
#include "common/parallel_for.h"
#include "engine/plan/cl_graph.h"
#include "engine/plan/level_loops.h"

namespace engine {
namespace {

constexpr double kFar = 1e3;            // field value of vertices outside the band measured
constexpr double kBandIntervals = 2.2;  // vertices within this of the last level are measured

// Linear interpolation of the distance field across a crease of it (where two parts of the level before are
// equally near: the diagonal of a corner) places a point farther than the spacing, by up to a quarter of it:
// such a point is moved back towards its nearest step (in XY, by its excess) and re-dropped, at most
// kSettleRounds times, until it lies within kSettleTolerance of the spacing. On a curved part (across a
// cylinder's axis) it places points up to 8 % nearer, which are kept: rows closer, scallops lower, each level
// up to 3 % closer than the spacing. (Moved out to the spacing, the bundled sample's rows left 0.0512 mm of
// its 0.05 on a bump, and the holed plate needed more spurs.)
constexpr int kSettleRounds = 3;
constexpr double kSettleTolerance = 0.01;  // of the spacing

void settle_on_spacing(ContourPoint& p, const CutStepBins& level_before, double spacing, const TipProbe& probe) {
  for (int round = 0; round < kSettleRounds; ++round) {
    const auto [d, step] = level_before.nearest(p, 2);
    if (!step || !(d > spacing * (1 + kSettleTolerance))) return;
    Vec3 away = p.contact - closest_on_segment(p.contact, step->a.contact, step->b.contact);
    away.z = 0;
    const double n = away.norm();
    if (!(n > 0)) return;
    const double move_mm = (d - spacing) * p.interval_mm / n;
    p.cl.x -= away.x * move_mm;
    p.cl.y -= away.y * move_mm;
    redrop(p, probe);
  }
}

// With `thinning`, the loop's points (one at every crossing of an offset edge) are thinned on their
// interpolated positions first and only those kept are dropped and placed; level_rows thins the placed row
// again on its exact points.
ContourRow row_of_level_loop(const LevelLoop& loop, std::uint32_t level, const CutStepBins& level_before,
                             double spacing, const TipProbe& probe, const PathThinning* thinning) {
  ContourRow row;
  row.level = level;
  for (const LevelPoint& p : loop.points)
    row.points.push_back({p.cl_mm, p.contact_mm, p.interval_mm, static_cast<std::int64_t>(p.near_vertex)});
  std::vector<std::size_t> kept;
  if (thinning) {
    kept = thinned_indices(row.points, true, *thinning);
  } else {
    for (std::size_t i = 0; i < row.points.size(); ++i) kept.push_back(i);
  }
  // A loop has a few hundred points and each is a drop or more: shared out a few at a time, or one worker
  // would take the whole loop.
  std::vector<ContourPoint> placed(kept.size());
  common::parallel_for(
      kept.size(),
      [&](std::size_t k, unsigned) {
        ContourPoint p = row.points[kept[k]];
        redrop_interpolated(p, probe);
        settle_on_spacing(p, level_before, spacing, probe);
        placed[k] = p;
      },
      8);
  row.points = std::move(placed);
  return row;
}

// The signed distance (in intervals, + on the inner side) from the rows [first, end), whose steps are in
// `bins`, over the vertices within the band around them, found by growing from the vertices their points lie
// nearest to. The outer side is measured one ring deep only (what marching triangles and the ridge loops read
// of it): the levels beyond it are cut already.
std::vector<double> distance_from_level(const RefinedOffset& refined, const std::vector<ContourRow>& rows,
                                        std::size_t first, const CutStepBins& bins, const std::vector<char>& inner) {
  const TriMesh& mesh = refined.offset_mesh;
  std::vector<TriMesh::VertexHandle> queue;
  std::vector<char> seen(mesh.n_vertices(), 0);
  for (std::size_t r = first; r < rows.size(); ++r)
    for (const ContourPoint& p : rows[r].points) {
      const auto v = TriMesh::VertexHandle(static_cast<int>(p.vertex));
      if (!seen[v.idx()]) seen[v.idx()] = 1, queue.push_back(v);
    }
  std::vector<double> field(mesh.n_vertices());
  for (const auto v : mesh.vertices()) field[v.idx()] = inner[v.idx()] ? kFar : -kFar;
  // Breadth first, a ring of vertices at a time: the distances of a ring are found in parallel, then the
  // ring within the band grows the next one in order (the same rings as a one-queue search).
  std::vector<double> d;
  while (!queue.empty()) {
    d.resize(queue.size());
    common::parallel_for(
        queue.size(), [&](std::size_t q, unsigned) { d[q] = bins.nearest(vertex_point(refined, queue[q]), 2).first; },
        32);  // a ring is a few hundred vertices
    std::vector<TriMesh::VertexHandle> next;
    for (std::size_t q = 0; q < queue.size(); ++q) {
      const auto v = queue[q];
      if (!(d[q] <= kBandIntervals)) continue;
      field[v.idx()] = inner[v.idx()] ? d[q] : -d[q];
      for (const auto w : mesh.vv_range(v))
        if (!seen[w.idx()] && (inner[v.idx()] || inner[w.idx()])) seen[w.idx()] = 1, next.push_back(w);
    }
    queue = std::move(next);
  }
  return field;
}

// A part whose farthest point lies less than this share of the coverage limit beyond the spacing would get a
// last level that is a sliver along its ridge: where the ridge is flat (the long axis of a rectangle) the field
// there varies by less than its own error, and the sliver broke into dozens of loops (28 spirals and 24 links
// on the two-areas rectangles at a spacing of 0.94 instead of two spirals).
constexpr double kSliverShare = 0.5;

// The last loops of the parts of the inner side of the level just measured that need one loop and no level:
//  - a part whose farthest point lies beyond `limit` but within `spacing` (the strip along the ridge where
//    two fronts met) gets one loop at half its farthest distance. Spurs would cover it along its length (about
//    8 x its length on the two-areas strips); the loop costs about twice its length and leaves every point of
//    it within `limit`;
//  - a part whose farthest point lies less than kSliverShare x `limit` beyond `spacing` gets its last loop at
//    that farthest distance less `limit` (or half of it, if more), not at the spacing:
//
//      level k    ----------------------------------------   (field 0)
//      at spacing   .  .  .  .  .  .  .  .  .  .  .  .  .     a sliver round the ridge: not cut
//      this loop  ..........................................  farthest - limit: the ridge within limit
//      ridge      ========================================   (field = farthest)
//
//    so every point of the part lies within `limit` of it or within `spacing` of level k, and no sliver is
//    cut. Those parts' field is lowered below the spacing in *field, so the level at the spacing skips them.
// Each loop comes with the distance it lies at, for settling (INFINITY for the ridge loops: nothing to settle
// them to).
std::vector<std::pair<LevelLoop, double>> last_loops(const RefinedOffset& refined, std::vector<double>& field,
                                                     const std::vector<char>& inner, double spacing, double limit) {
  const TriMesh& mesh = refined.offset_mesh;
  std::vector<std::pair<LevelLoop, double>> loops;
  std::vector<char> seen(mesh.n_vertices(), 0);
  auto inside = [&](TriMesh::VertexHandle v) { return inner[v.idx()] && field[v.idx()] > 0; };
  for (const auto seed : mesh.vertices()) {
    if (seen[seed.idx()] || !inside(seed)) continue;
    // One part: the inner vertices joined to `seed`, and the farthest distance in it.
    std::vector<TriMesh::VertexHandle> part{seed};
    seen[seed.idx()] = 1;
    double farthest = 0;
    for (std::size_t q = 0; q < part.size(); ++q) {
      farthest = std::max(farthest, field[part[q].idx()]);
      for (const auto w : mesh.vv_range(part[q]))
        if (!seen[w.idx()] && inside(w)) seen[w.idx()] = 1, part.push_back(w);
    }
    const bool ridge = farthest > limit && farthest < spacing;
    const bool sliver = farthest >= spacing && farthest < spacing + kSliverShare * limit;
    if (!ridge && !sliver) continue;
    // The field of this part alone (its outer neighbours keep their negative values).
    std::vector<double> own(mesh.n_vertices(), -kFar);
    for (const auto v : part) {
      own[v.idx()] = field[v.idx()];
      for (const auto w : mesh.vv_range(v))
        if (!inside(w)) own[w.idx()] = field[w.idx()];
    }
    const double at = ridge ? farthest / 2 : std::max(farthest / 2, farthest - limit);
    for (LevelLoop& loop : extract_level_loops(mesh, refined.vertex_data, own, at, 1))
      loops.emplace_back(std::move(loop), ridge ? INFINITY : spacing);
    if (sliver)
      for (const auto v : part) field[v.idx()] = std::min(field[v.idx()], spacing / 2);
  }
  return loops;
}

}  // namespace

std::vector<ContourRow> level_rows(const RefinedOffset& refined, double spacing, double limit, const TipProbe& probe,
                                   double cell_mm, std::size_t* areas, const PathThinning* thinning) {
  const TriMesh& mesh = refined.offset_mesh;
  const CLGraph graph(mesh);
  *areas = graph.area_count();
  for (const auto& loops : graph.loops_of_area())
    if (loops.empty())
      throw common::InputError(
          "planning along levels needs a boundary on every connected area (a closed surface "
          "has none): use --strategy vertex-spiral");
  std::vector<ContourRow> rows;
  for (const auto& loop : graph.boundary_loops()) {
    ContourRow row;
    for (const VertexId v : loop)
      row.points.push_back(vertex_point(refined, TriMesh::VertexHandle(static_cast<int>(v))));
    if (thinning) thin_path(row, *thinning);
    rows.push_back(std::move(row));
  }
  std::vector<char> inner(mesh.n_vertices(), 1);
  std::size_t first = 0;
  // No part needs more levels than its CL extent over the smallest spacing, four times over: beyond that the
  // levels stopped advancing (a field that does not measure the surface), which must end, not hang.
  Vec3 lo{INFINITY, INFINITY, INFINITY}, hi{-INFINITY, -INFINITY, -INFINITY};
  double least_interval_mm = INFINITY;
  for (const auto v : mesh.vertices()) {
    const Vec3 p = to_vec3(mesh.point(v));
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    if (refined.vertex_data[v.idx()].interval_mm > 0)
      least_interval_mm = std::min(least_interval_mm, refined.vertex_data[v.idx()].interval_mm);
  }
  const double most_levels = 4 * distance(lo, hi) / (spacing * least_interval_mm) + 16;
  for (std::uint32_t level = 1; first < rows.size(); ++level) {
    if (level > most_levels)
      throw common::RuntimeError(
          fmt::format("the levels stopped advancing after {} levels (a surface whose contact "
                      "distance does not measure it): plan it with --strategy vertex-spiral",
                      level - 1));
    CutStepBins level_before(cell_mm);
    add_loop_steps(level_before, rows, first);
    std::vector<double> field = distance_from_level(refined, rows, first, level_before, inner);
    const auto last = last_loops(refined, field, inner, spacing, limit);
    for (const auto v : mesh.vertices())
      if (field[v.idx()] < spacing) inner[v.idx()] = 0;
    first = rows.size();
    for (const LevelLoop& loop : extract_level_loops(mesh, refined.vertex_data, field, spacing, 1))
      rows.push_back(row_of_level_loop(loop, level, level_before, spacing, probe, thinning));
    for (const auto& [loop, settle] : last)
      rows.push_back(row_of_level_loop(loop, level, level_before, settle, probe, thinning));
    if (thinning)
      for (std::size_t r = first; r < rows.size(); ++r) thin_path(rows[r], *thinning);
  }
  for (ContourRow& row : rows) row.spurs.resize(row.points.size());
  return rows;
}

}  // namespace engine
