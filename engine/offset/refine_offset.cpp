#include "engine/offset/refine_offset.h"

#include <array>
#include <bit>
#include <chrono>
#include <unordered_set>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>

#include <spdlog/spdlog.h>
#include <tbb/task_group.h>

#include "common/error.h"
#include "engine/offset/cl_surface_interpolator.h"
#include "engine/offset/exact_snap.h"
#include "engine/offset/offset_vertices.h"
#include "engine/offset/refine_stats.h"
#include "engine/subdivide/coarsen.h"
#include "engine/subdivide/local_loop.h"
#include "engine/subdivide/remesh.h"
#include "engine/subdivide/ring_align.h"

namespace engine {

namespace {

using Clock = std::chrono::steady_clock;

constexpr std::size_t kMaxExactGenerations = 48;
// Below a remeshed vertex's stand-in height the exact one rarely lies by more than this (a chord of a concave
// CL surface sags e^2 / 8 R above it): the guided drop searches from there.
constexpr double kGuessMarginMm = 0.05;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

void check_options(const RefineOptions& options, const CutterLocator* locator) {
  validate_interval_inputs(options.radius_mm, options.scallop_mm);
  if (options.vertex_limit == 0) throw common::InputError("vertex_limit must be at least 1, got 0");
  if (options.mode == RefineMode::exact && locator == nullptr) {
    throw common::InputError("refine mode 'exact' needs the drop-cutter of the design mesh (none given)");
  }
}

// The exact CL surface at (x, y): the drop-cutter's position and contact, with the interval of the contact's
// design face (the smallest of its three vertices', so a required interval is never overstated). A guessed CL
// height lets the drop skip every triangle that cannot lift the ball above the guess less a margin; where the
// answer is lower still, the locator falls back to the full drop, so the answer is exact either way.
GuidedSampler exact_sampler(const CutterLocator& locator, const TriMesh& design_mesh,
                            const VertexIntervals& intervals) {
  return [&locator, &design_mesh, &intervals](double x_mm, double y_mm,
                                              double guess_cl_z_mm) -> std::optional<SurfaceSample> {
    const auto location = locator.locate_above(x_mm, y_mm, guess_cl_z_mm - kGuessMarginMm);
    if (!location || location->face < 0 || location->face >= static_cast<std::int64_t>(design_mesh.n_faces()))
      return std::nullopt;
    SurfaceSample sample;
    sample.cl_point = {location->cl_point.x, location->cl_point.y, location->cl_point.z};
    sample.contact = {location->contact.x, location->contact.y, location->contact.z};
    sample.interval_mm = std::numeric_limits<double>::infinity();
    for (const auto vertex : design_mesh.fv_range(TriMesh::FaceHandle(static_cast<int>(location->face)))) {
      const auto v = static_cast<std::size_t>(vertex.idx());
      if (intervals.interval_mm[v] < sample.interval_mm) {
        sample.interval_mm = intervals.interval_mm[v];
        sample.curvature_radius_mm = intervals.curvature_radius_mm[v];
      }
      sample.concave_unreachable = sample.concave_unreachable || intervals.concave_unreachable[v] != 0;
    }
    return sample;
  };
}

// A CL point's exact bit pattern, to tell vertices the remeshing left in place from moved or new ones.
using PointKey = std::array<std::uint64_t, 3>;
struct PointKeyHash {
  std::size_t operator()(const PointKey& k) const { return k[0] * 0x9E3779B97F4A7C15ull ^ (k[1] + (k[2] << 7)); }
};
PointKey point_key(const OpenMesh::Vec3d& p) {
  return {std::bit_cast<std::uint64_t>(p[0]), std::bit_cast<std::uint64_t>(p[1]), std::bit_cast<std::uint64_t>(p[2])};
}

// Remeshes the exact CL mesh towards the interval (remesh.h) on a linear stand-in of itself, then re-drops
// every vertex: the remesher's many samples cost a fraction of a drop each, and the result is exact again.
void remesh_exact(TriangleList& list, const CutterLocator& locator, const TriMesh& design_mesh,
                  const VertexIntervals& intervals, const RefineOptions& options, RefineStats* stats) {
  const auto stage = Clock::now();
  RemeshOptions remesh_options;
  remesh_options.vertex_limit = options.vertex_limit;
  const ClSurfaceInterpolator stand_in(list);
  std::unordered_set<PointKey, PointKeyHash> exact_points;
  exact_points.reserve(list.vertex_count());
  for (const auto& p : list.cl_points) exact_points.insert(point_key(p));
  const SurfaceSampler interpolated = [&stand_in](double x, double y) { return stand_in.sample(x, y); };
  stats->remesh_vertices_in = list.vertex_count();
  if (options.ring_align) {
    // The levels' merges need a fine mesh: edges over ring_fine_split_ratio are split (no collapses, no
    // relaxation, so vertices already exact stay exact) on the stand-in first.
    RemeshOptions fine = remesh_options;
    fine.split_ratio = fine.max_ratio = options.ring_fine_split_ratio;
    fine.collapse_ratio = 0;
    fine.relax_step = 0;
    fine.max_passes = 8;
    const RemeshResult split = remesh_towards_interval(list, interpolated, fine);
    const RingAlignResult rings = align_to_boundary_rings(list, RingAlignOptions{});
    stats->ring_levels = rings.levels;
    stats->ring_off_level_left = rings.off_level_left;
    spdlog::debug(
        "ring alignment: {} -> {} vertices by splits, -> {} on {} levels ({} crossings, {} left between "
        "levels, {} faces refused)",
        split.vertices_before, split.vertices_after, rings.vertices_after, rings.levels, rings.crossings,
        rings.off_level_left, rings.faces_refused);
  } else {
    const RemeshResult remeshed = remesh_towards_interval(list, interpolated, remesh_options);
    spdlog::debug("remesh: {} -> {} vertices in {} passes ({} splits, {} collapses, {} flips, {} moves)",
                  remeshed.vertices_before, remeshed.vertices_after, remeshed.passes, remeshed.splits,
                  remeshed.collapses, remeshed.flips, remeshed.moves);
  }
  stats->remesh_vertices_out = list.vertex_count();
  stats->remesh_s = seconds_since(stage);
  // Vertices the remeshing never moved are still where the drop-cutter put them: only the others are dropped.
  const auto drop_stage = Clock::now();
  std::vector<std::uint8_t> moved(list.vertex_count(), 1);
  for (std::size_t v = 0; v < list.vertex_count(); ++v)
    moved[v] = exact_points.count(point_key(list.cl_points[v])) ? 0 : 1;
  const SnapStats snap = resample(list, exact_sampler(locator, design_mesh, intervals), &moved);
  stats->unreachable_vertices += snap.unreachable;
  stats->exact_s += seconds_since(drop_stage);
}

}  // namespace

RefineMode parse_refine_mode(const std::string& name) {
  if (name == "paper") return RefineMode::paper;
  if (name == "exact") return RefineMode::exact;
  throw common::InputError("unknown refine mode '" + name + "' (expected paper or exact)");
}

RefinedOffset refine_offset_mesh(const TriMesh& design_mesh, const RefineOptions& options,
                                 const CutterLocator* locator) {
  check_options(options, locator);
  if (design_mesh.n_faces() == 0) throw common::InputError("the design mesh has no triangle to offset");
  const auto start = Clock::now();
  RefineStats stats;
  stats.triangles_in = design_mesh.n_faces();

  // Coarsening works on a copy of the design mesh's connectivity. Copying a million faces is one core's work
  // and most of it is the kernel's first touch of fresh pages, so it runs beside the curvature and offset
  // stages (on one thread: after them, when wait() runs it).
  TriMesh topology;
  tbb::task_group copying;
  if (options.coarsen) copying.run([&] { topology = design_mesh; });
  auto stage = Clock::now();
  VertexIntervals intervals;
  TriangleList list;
  try {
    intervals =
        compute_vertex_intervals(design_mesh, options.radius_mm, options.scallop_mm, options.model, options.curvature);
    stats.concave_flags = intervals.concave_flags;
    stats.normals_curvature_s = seconds_since(stage);
    stage = Clock::now();
    list = offset_design_mesh(design_mesh, intervals, options.radius_mm);
    stats.offset_s = seconds_since(stage);
  } catch (...) {
    copying.wait();  // the copy reads design_mesh: it must end before the caller's stack unwinds
    throw;
  }
  copying.wait();

  const bool exact = options.mode == RefineMode::exact;
  // Coarsening first (on the paper positions, whose contacts are the design vertices): it only removes
  // vertices and keeps the survivors where they are, so exact mode then drops far fewer points, each with the
  // paper position as a floor. Edges the drop lengthens past their interval are split below.
  if (options.coarsen) {
    stage = Clock::now();
    CoarsenOptions coarsen_options;
    if (exact && options.ring_align) {  // ring alignment needs a fine mesh to merge onto its levels
      coarsen_options.short_edge_ratio = options.ring_fine_short_ratio;
      coarsen_options.target_ratio = options.ring_fine_target_ratio;
    }
    const CoarsenResult coarsened = coarsen_offset(list, coarsen_options, &topology);
    stats.vertices_removed = coarsened.vertices_removed;
    stats.coarsen_s = seconds_since(stage);
  }

  if (exact) {
    stage = Clock::now();
    const SnapStats snap = snap_to_exact(list, *locator, nullptr, true);
    stats.paper_vs_exact_max_mm = snap.max_move_mm;
    stats.offset_vs_exact_max_mm = snap.max_move_mm;
    stats.unreachable_vertices = snap.unreachable;
    stats.exact_s += seconds_since(stage);
    if (options.coarsen) remesh_exact(list, *locator, design_mesh, intervals, options, &stats);
  }

  LocalLoopOptions loop_options;
  loop_options.vertex_limit = options.vertex_limit;
  // Exact mode keeps every existing vertex where the drop-cutter put it (Eq. 6 would only shift its (x, y))
  // and puts new vertices at edge midpoints before dropping them: positions come from the drop-cutter, and
  // midpoints halve every split edge, so refinement across a crease converges.
  loop_options.update_even_vertices = !exact;
  loop_options.midpoint_odd_vertices = exact;
  std::vector<std::uint8_t> moved(list.vertex_count(), 0);
  if (!exact) {
    stage = Clock::now();
    const LocalLoopResult loop = local_loop_subdivide(list, loop_options, &moved);
    stats.subdivide_s += seconds_since(stage);
    stats.generations = loop.generations;
    stats.vertices_added = loop.vertices_added;
    if (locator != nullptr) {  // report how far the paper's final positions are from exact ones; keep them
      stage = Clock::now();
      TriangleList probe = list;
      const SnapStats snap = snap_to_exact(probe, *locator, nullptr);
      stats.paper_vs_exact_max_mm = snap.max_move_mm;
      stats.unreachable_vertices = snap.unreachable;
      stats.exact_s += seconds_since(stage);
    }
  } else {
    // Each generation's new vertices are dropped before the next generation judges the edges, so every
    // split is decided on exact contacts (a contact can jump across a crease the Loop position hides).
    const LongEdgeTest is_long = [&list](std::uint32_t a, std::uint32_t b) { return edge_is_long(list, a, b); };
    while (true) {
      stage = Clock::now();
      const std::size_t added = local_loop_generation(list, is_long, loop_options, &moved);
      stats.subdivide_s += seconds_since(stage);
      if (added == 0) break;
      stats.vertices_added += added;
      stage = Clock::now();
      const SnapStats snap = snap_to_exact(list, *locator, &moved);  // midpoints: not paper positions
      stats.unreachable_vertices += snap.unreachable;
      stats.exact_s += seconds_since(stage);
      // A few edges at creases the ball bridges can keep splitting (their contacts jump while the CL points
      // close in only slowly where the CL surface is steep): stop, and report them as long_edges_left.
      if (++stats.generations >= kMaxExactGenerations) break;
    }
  }

  RefinedOffset refined;
  stage = Clock::now();
  const std::size_t skipped = build_tri_mesh(list, &refined.offset_mesh);
  if (skipped > 0) {
    throw common::RuntimeError("refined offset mesh: " + std::to_string(skipped) +
                               " triangles would make a non-manifold edge (the design mesh is not manifold there)");
  }
  refined.vertex_data.resize(list.vertex_count());
  for (std::size_t v = 0; v < list.vertex_count(); ++v) {
    const auto& c = list.contacts[v];
    refined.vertex_data[v] = {Vec3{c[0], c[1], c[2]}, list.interval_mm[v], list.curvature_radius_mm[v],
                              list.concave_unreachable[v] != 0};
  }
  fill_edge_stats(list, refined.offset_mesh, &stats);
  stats.mesh_and_stats_s = seconds_since(stage);
  stats.total_s = seconds_since(start);
  stats.peak_memory_mb = peak_memory_mb();
  refined.stats = stats;
  return refined;
}

}  // namespace engine
