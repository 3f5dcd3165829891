#include "engine/plan/level_spiral_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <unordered_map>

#include <spdlog/spdlog.h>

#include "common/parallel_for.h"
#include "common/phase_clock.h"
#include "engine/plan/cl_graph.h"
#include "engine/plan/contour_coverage.h"
#include "engine/plan/contour_levels.h"
#include "engine/plan/contour_writer.h"
#include "engine/plan/level_tree.h"
#include "engine/plan/spiral_morph.h"
#include "engine/plan/surface_link.h"

namespace engine {
namespace {

constexpr double kSamePointMm = 1e-6;
// Thinning (thin_path) of the revolutions and the paths: a dropped point may sit this far off its neighbours'
// chord, vertically (of the gouge tolerance: the guard refines past half of it) and sideways (of the largest
// interval); steps stay within this many intervals.
constexpr double kThinRise = 0.25;
constexpr double kThinSideIntervals = 0.005;
constexpr double kThinStepIntervals = 0.5;
// Of the coverage limit and of the allowance: how far inside an outline the first revolution may stand and
// still cut it, and what it may leave there (below the spurs' judge, so the rim does not call for spurs).
constexpr double kOutlineReach = 0.9;
// At most one outline point in this many (points and step middles) left to spurs.
constexpr std::size_t kRimMissShare = 10;
// And at most this many one after another (a convex corner misses its point and the middles beside it).
constexpr std::size_t kLongestRimMissRun = 3;
// Nor on a rim steeper than 70 degrees: there the outline's staircase stands out along the wall between its
// points, farther than a spur to each point would reach.
constexpr double kLeastMissNormalZ = 0.34;

void append(ContourRow& path, const ContourPoint& p) {
  if (!path.points.empty() && distance(path.points.back().cl, p.cl) < kSamePointMm) return;
  path.points.push_back(p);
}

// How much of an outline the spiral's first revolution may cut for it (see outline_start).
struct OutlineShare {
  double most_param = 0;  // of the outline's parameter, from its start
  double radius_mm = 0;   // of the ball
  double allowed_mm = 0;  // the most material the revolution may leave on the outline
};

// The first outline point the path cuts. The first revolution runs from the outline (w = 0) to the next level
// (w = 1), w of a level spacing inside the outline at parameter w:
//
//   outline    o----o----o----o----o----o----o----o----o----o----o  o: cut once round, from here
//   revolution *---*----*-----*------*-------*--------*---------*   (the rim is within its reach before)
//              ^ the outline's start                 ^ most_param
//
// so before some parameter the revolution alone leaves the rim within the allowance, and cutting the outline
// there would only cut half a strip of air beyond it. Each outline point and the middle of each of its steps
// in that stretch is measured against the revolution's swept balls. The revolution passes a convex corner of
// the outline a whole spacing off (the morph takes it across): such few points are left to the coverage's
// spurs (*misses gets them). The stretch ends before a miss on a rim steeper than 70 degrees, a run of more
// than kLongestRimMissRun misses, or more than one miss in kRimMissShare points (a jagged rim).
std::size_t outline_start(const SpiralRing& outline, const ContourRow& first_revolution, const OutlineShare& share,
                          double cell_mm, std::vector<ContourPoint>* misses) {
  const CutStepBins turn = row_step_bins({first_revolution}, cell_mm);
  const auto covered = [&](const ContourPoint& p) {
    return turn.any_leaving_at_most(p, share.radius_mm, share.allowed_mm, 1);
  };
  std::size_t first = 0;
  const std::size_t n = outline.points.size();
  std::vector<ContourPoint> missed;
  std::size_t run = 0, longest_run = 0;  // points missed one after another
  while (first + 1 < n && outline.param[first + 1] <= share.most_param) {
    const ContourPoint& a = outline.points[first];
    const ContourPoint& b = outline.points[first + 1];
    const ContourPoint middle = step_middle(a, b);
    const std::size_t before = missed.size();
    bool steep_miss = false;
    for (const ContourPoint* p : {&a, &middle}) {
      run = covered(*p) ? 0 : run + 1;
      if (run == 0) continue;
      missed.push_back(*p);
      longest_run = std::max(longest_run, run);
      steep_miss = steep_miss || (p->cl.z - p->contact.z) < kLeastMissNormalZ * share.radius_mm;
    }
    if (steep_miss || longest_run > kLongestRimMissRun || missed.size() > 1 + 2 * (first + 1) / kRimMissShare) {
      missed.resize(before);
      break;
    }
    ++first;
  }
  // The last point skipped (the one before `first`) was judged as a; `first` itself is cut.
  misses->insert(misses->end(), missed.begin(), missed.end());
  return first;
}

// STEP 3 for one chain: its first loop once round from `start` (an outline only where the first revolution
// does not cut it for it), the revolutions, its last loop once round. Each ring is inherited from the one
// before (serial, and cheap); the revolutions' thinning and drops, which are most of the work, then run all at
// once on every core.
ContourRow chain_path(const std::vector<ContourRow>& rows, const std::vector<std::uint32_t>& chain, std::size_t start,
                      const OutlineShare& outline_share, double cell_mm, const PathThinning& thinning,
                      const TipProbe& probe, std::vector<ContourPoint>* rim_misses) {
  ContourRow path;
  path.closed = false;
  path.level = rows[chain.front()].level;
  SpiralRing ring = ring_from_start(rows[chain.front()].points, start);
  const SpiralRing first_ring = ring;
  // The morph blends the points of both rings (twice a level's points): thinned first, on their XY (exact
  // already) and interpolated heights, only those kept are dropped. The dropped path is thinned again
  // before coverage, and the gouge guard checks every step.
  std::vector<ContourRow> revolutions(chain.size() > 1 ? chain.size() - 1 : 0);
  for (std::size_t k = 1; k < chain.size(); ++k) {
    std::vector<ContourPoint> feet;
    SpiralRing inner = inherit_ring(ring, rows[chain[k]].points, cell_mm, &feet);
    revolutions[k - 1].closed = false;
    revolutions[k - 1].points = morph_revolution(inner, feet);
    ring = std::move(inner);
  }
  common::parallel_for(
      revolutions.size(), [&](std::size_t k, unsigned) { thin_path(revolutions[k], thinning); }, 1);
  std::vector<std::pair<std::uint32_t, std::uint32_t>> points;  // (revolution, point) of every drop
  for (std::size_t k = 0; k < revolutions.size(); ++k)
    for (std::size_t i = 0; i < revolutions[k].points.size(); ++i)
      points.emplace_back(static_cast<std::uint32_t>(k), static_cast<std::uint32_t>(i));
  common::parallel_for(points.size(), [&](std::size_t j, unsigned) {
    redrop_interpolated(revolutions[points[j].first].points[points[j].second], probe);
  });
  const bool outline = rows[chain.front()].level == 0 && !revolutions.empty();
  const std::size_t first =
      outline ? outline_start(first_ring, revolutions.front(), outline_share, cell_mm, rim_misses) : 0;
  for (std::size_t k = first; k < first_ring.points.size(); ++k) append(path, first_ring.points[k]);
  append(path, first_ring.points.front());
  for (const ContourRow& revolution : revolutions)
    for (const ContourPoint& p : revolution.points) append(path, p);
  if (chain.size() > 1) {
    for (const ContourPoint& p : ring.points) append(path, p);
    append(path, ring.points.front());
  }
  return path;
}

// The chains' paths in cutting order: depth first from each root (the nearest root left next), each child
// chain of a loop with several children started at its point nearest the tool, the nearest child first.
class ChainOrder {
 public:
  ChainOrder(const std::vector<ContourRow>& rows, const LevelTree& tree,
             const std::vector<std::vector<std::uint32_t>>& chains, const OutlineShare& outline_share, double cell_mm,
             const PathThinning& thinning, const TipProbe& probe)
      : rows_(rows),
        tree_(tree),
        chains_(chains),
        outline_share_(outline_share),
        cell_mm_(cell_mm),
        thinning_(thinning),
        probe_(probe) {
    for (std::uint32_t c = 0; c < chains.size(); ++c) chain_of_row_[chains[c].front()] = c;
  }

  std::vector<ContourRow> paths() {
    std::vector<std::uint32_t> roots;
    for (const auto& chain : chains_)
      if (tree_.parent[chain.front()] < 0) roots.push_back(chain.front());
    visit_nearest_first(roots);
    return std::move(paths_);
  }

  /// The outline points left to the first revolutions that they leave over the allowance (after paths()).
  const std::vector<ContourPoint>& rim_misses() const { return rim_misses_; }

 private:
  void visit_nearest_first(std::vector<std::uint32_t> first_rows) {
    while (!first_rows.empty()) {
      std::size_t pick = 0, start = 0;
      double best = std::numeric_limits<double>::infinity();
      for (std::size_t k = 0; k < first_rows.size(); ++k) {
        const ContourRow& row = rows_[first_rows[k]];
        const std::size_t s = paths_.empty() ? 0 : nearest_point(row, tool_);
        const double d = paths_.empty() ? static_cast<double>(k) : distance(row.points[s].cl, tool_);
        if (d < best) best = d, pick = k, start = s;
      }
      const std::uint32_t first = first_rows[pick];
      first_rows.erase(first_rows.begin() + static_cast<std::ptrdiff_t>(pick));
      const std::vector<std::uint32_t>& chain = chains_[chain_of_row_.at(first)];
      paths_.push_back(chain_path(rows_, chain, start, outline_share_, cell_mm_, thinning_, probe_, &rim_misses_));
      tool_ = paths_.back().points.back().cl;
      visit_nearest_first(tree_.children[chain.back()]);
    }
  }

  const std::vector<ContourRow>& rows_;
  const LevelTree& tree_;
  const std::vector<std::vector<std::uint32_t>>& chains_;
  OutlineShare outline_share_;
  double cell_mm_;
  const PathThinning& thinning_;
  const TipProbe& probe_;
  std::unordered_map<std::uint32_t, std::uint32_t> chain_of_row_;
  std::vector<ContourRow> paths_;
  std::vector<ContourPoint> rim_misses_;
  Vec3 tool_;
};

// The outline points the first revolutions left over the allowance (outline_start), as the rest of the path
// leaves them, joined to the coverage's open points (most material first; the CL faces' samples lie inside the
// outline and do not see its rim).
void add_rim_misses(const std::vector<ContourPoint>& misses, const CutStepBins& bins, const CoverageLimits& limits,
                    std::vector<std::pair<double, ContourPoint>>& open) {
  const auto sorted_end = static_cast<std::ptrdiff_t>(open.size());
  for (const ContourPoint& p : misses) {
    const double material_mm = bins.least_residue_mm(p, limits.radius_mm, 2);
    if (material_mm > limits.allowed_mm) open.emplace_back(std::min(material_mm, 1e3), p);
  }
  // open is already most first; the misses go in after the open points of equal material.
  const auto most_first = [](const auto& a, const auto& b) { return a.first > b.first; };
  std::stable_sort(open.begin() + sorted_end, open.end(), most_first);
  std::inplace_merge(open.begin(), open.begin() + sorted_end, open.end(), most_first);
}

// STEP 5: the paths one after another; within an area the tool feeds from one to the next over the CL
// surface along the shortest chain of offset edges (every vertex of the area may be passed: the ball stays
// on the exact CL surface, and the gouge guard checks every step).
void walk_paths(const RefinedOffset& refined, const std::vector<ContourRow>& paths, const PathSettings& settings,
                ContourToolPath& out, common::PhaseClock& clock) {
  ContourWriter writer(settings, out);
  std::optional<CLGraph> graph;
  std::vector<std::uint8_t> passable;
  for (const ContourRow& path : paths) {
    if (path.points.empty()) continue;
    const ContourPoint& start = path.points.front();
    if (writer.started() && !ContourWriter::within_step(writer.at(), start) && writer.at().vertex >= 0 &&
        start.vertex >= 0) {
      if (!graph) {
        graph.emplace(refined.offset_mesh);
        passable.assign(graph->vertex_count(), 1);
      }
      const auto from = static_cast<VertexId>(writer.at().vertex), to = static_cast<VertexId>(start.vertex);
      if (graph->area_of(from) == graph->area_of(to)) {
        const std::vector<VertexId> chain =
            find_surface_link(*graph, passable, from, to, std::numeric_limits<double>::infinity());
        std::vector<ContourPoint> points;
        for (const VertexId v : chain) points.push_back(vertex_point(refined, TriMesh::VertexHandle(v)));
        // The link ends on the path's start, a step over the surface from its nearest vertex (the gouge guard
        // checks it as any feed): where the contact jumps the step is short in CL yet long in contact distance,
        // and would otherwise be taken for a gap.
        points.push_back(start);
        writer.link(points);
      }
    }
    writer.walk_open(path);
  }
  clock.lap("walk");
  out.path = writer.finish();
}

}  // namespace

ContourToolPath plan_level_spiral(const RefinedOffset& refined, const TipProbe& probe, const ContourOptions& options,
                                  const PathSettings& settings, double scallop_mm) {
  check_contour_options(options, scallop_mm);
  common::PhaseClock clock("spiral");
  ContourToolPath out;
  double max_interval = 0;
  for (const OffsetVertexData& d : refined.vertex_data) max_interval = std::max(max_interval, d.interval_mm);
  const double limit = options.coverage_ratio * 0.5;
  const PathThinning thinning{kThinRise * settings.gouge.tolerance_mm, kThinSideIntervals * max_interval,
                              kThinStepIntervals};
  // The levels themselves are not thinned: measured from thinned levels, the next ones left the bundled sample
  // 0.0507 mm of its 0.05 (on its seam) where unthinned ones leave 0.0496.
  const std::vector<ContourRow> levels =
      level_rows(refined, options.level_spacing, limit, probe, max_interval, &out.areas);
  for (const ContourRow& r : levels) out.levels = std::max<std::size_t>(out.levels, r.level + 1);
  clock.lap("levels");
  const LevelTree tree = level_tree(levels, max_interval);
  const auto chains = level_chains(tree);
  out.chains = chains.size();
  // The outline is left to the first revolution up to where it stands kOutlineReach x the coverage limit inside;
  // what it leaves there is measured, to the share of the allowance the spurs' judge would also allow.
  const OutlineShare outline_share{kOutlineReach * limit / options.level_spacing, settings.radius_mm,
                                   kOutlineReach * options.residue_share * scallop_mm};
  ChainOrder order(levels, tree, chains, outline_share, max_interval, thinning, probe);
  std::vector<ContourRow> paths = order.paths();
  clock.lap("revolutions");
  for (ContourRow& p : paths) {
    thin_path(p, thinning);
    split_bent_steps(p, settings.radius_mm, settings.gouge.tolerance_mm, probe);
  }
  clock.lap("bent steps");
  CutStepBins bins = row_step_bins(paths, max_interval);
  const CoverageLimits limits{options.residue_share * scallop_mm, settings.radius_mm, limit,
                              settings.gouge.tolerance_mm};
  std::size_t unreachable = 0;
  auto open = uncovered_points(refined, bins, limits, probe, &unreachable);
  add_rim_misses(order.rim_misses(), bins, limits, open);
  clock.lap("coverage");
  const std::size_t unspurred = add_coverage_spurs(paths, bins, open, limits, probe);
  spdlog::debug("spiral: {} open points, {} out of reach, {} left by the spurs", open.size(), unreachable, unspurred);
  out.coverage_left = unreachable + unspurred;
  clock.lap("spurs");
  walk_paths(refined, paths, settings, out, clock);
  clock.lap("gouge guard");
  return out;
}

}  // namespace engine
