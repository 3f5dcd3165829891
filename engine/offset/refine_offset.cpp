#include "engine/offset/refine_offset.h"

#include <chrono>
#include <sstream>

#include "common/error.h"
#include "engine/offset/exact_snap.h"
#include "engine/offset/offset_vertices.h"
#include "engine/offset/refine_stats.h"
#include "engine/subdivide/coarsen.h"
#include "engine/subdivide/local_loop.h"

namespace engine {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Exact mode splits and re-drops in rounds: a re-dropped vertex can lengthen an edge again.
constexpr int kMaxExactRounds = 12;

void check_options(const RefineOptions& options, const CutterLocator* locator) {
  validate_interval_inputs(options.radius_mm, options.scallop_mm);
  if (options.vertex_limit == 0) throw common::InputError("vertex_limit must be at least 1, got 0");
  if (options.mode == RefineMode::exact && locator == nullptr) {
    throw common::InputError("refine mode 'exact' needs the drop-cutter of the design mesh (none given)");
  }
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

  auto stage = Clock::now();
  const VertexIntervals intervals =
      compute_vertex_intervals(design_mesh, options.radius_mm, options.scallop_mm, options.model);
  stats.concave_flags = intervals.concave_flags;
  stats.normals_curvature_s = seconds_since(stage);

  stage = Clock::now();
  TriangleList list = offset_design_mesh(design_mesh, intervals, options.radius_mm);
  stats.offset_s = seconds_since(stage);

  const bool exact = options.mode == RefineMode::exact;
  if (exact) {
    stage = Clock::now();
    const SnapStats snap = snap_to_exact(list, *locator, nullptr);
    stats.paper_vs_exact_max_mm = snap.max_move_mm;
    stats.offset_vs_exact_max_mm = snap.max_move_mm;
    stats.unreachable_vertices = snap.unreachable;
    stats.exact_s += seconds_since(stage);
  }

  if (options.coarsen) {
    stage = Clock::now();
    const CoarsenResult coarsened = coarsen_offset(list, CoarsenOptions{});
    stats.vertices_removed = coarsened.vertices_removed;
    stats.coarsen_s = seconds_since(stage);
  }

  LocalLoopOptions loop_options;
  loop_options.vertex_limit = options.vertex_limit;
  std::vector<std::uint8_t> moved(list.vertex_count(), 0);
  for (int round = 0; round < (exact ? kMaxExactRounds : 1); ++round) {
    stage = Clock::now();
    const LocalLoopResult loop = local_loop_subdivide(list, loop_options, &moved);
    stats.subdivide_s += seconds_since(stage);
    stats.generations += loop.generations;
    stats.vertices_added += loop.vertices_added;
    if (!exact || loop.vertices_added == 0) break;
    stage = Clock::now();
    const SnapStats snap = snap_to_exact(list, *locator, &moved);
    stats.paper_vs_exact_max_mm = std::max(stats.paper_vs_exact_max_mm, snap.max_move_mm);
    stats.unreachable_vertices += snap.unreachable;
    stats.exact_s += seconds_since(stage);
  }

  RefinedOffset refined;
  std::size_t skipped = 0;
  refined.offset_mesh = to_tri_mesh(list, &skipped);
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
  stats.total_s = seconds_since(start);
  stats.peak_memory_mb = peak_memory_mb();
  refined.stats = stats;
  return refined;
}

}  // namespace engine
