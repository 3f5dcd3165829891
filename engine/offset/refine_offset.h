#pragma once
// The offset + local subdivision stage (seed paper Sec. 2.2-2.3), as one call for the planner:
//
//   design mesh --normals, curvature--> interval L per vertex --offset by r--> CL mesh (ball centres)
//     --[coarsen towards L]--> --[exact: drop-cutter at each (x, y), then remesh towards L on the exact surface]-->
//     --local Loop subdivision (exact: new vertices dropped, long edges split again)--> RefinedOffset
//
// Edge constraint: an offset edge is long when the distance between the CONTACT points of its two ends exceeds
// the smaller interval of the two (not its own CL length: in concave regions CL edges span contact points
// farther apart than themselves: the interval of Eq. 2-4 is measured between contact points).
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "engine/geometry/curvature.h"
#include "engine/geometry/path_interval.h"
#include "engine/core/vec3.h"
#include "engine/core/tri_mesh.h"
#include "engine/offset/cutter_locator.h"

namespace engine {

class DropCutter;

/// paper: positions as the seed computes them (vertex + r n, Loop positions for new vertices).
/// exact: every vertex then moved to the exact drop-cutter CL point at its (x, y) (no CL point gouges); the
/// subdivision adds odd vertices at edge midpoints and drops them, leaving existing exact vertices alone.
enum class RefineMode { paper, exact };

/// Parses "paper" | "exact"; InputError naming the value otherwise.
RefineMode parse_refine_mode(const std::string& name);

struct RefineOptions {
  double radius_mm = 4;      // ball radius r
  double scallop_mm = 0.01;  // scallop height h
  IntervalModel model = IntervalModel::exact_eq2;
  CurvatureMeasure curvature = CurvatureMeasure::principal;  // the radius the interval is judged by
  RefineMode mode = RefineMode::exact;
  std::size_t vertex_limit = 5000000;    // MachineProfile::vertex_limit; InputError beyond it
  bool coarsen = true;                   // collapse edges far shorter than L (dense scans, fine CAD);
                                         // exact mode then also remeshes towards L (remesh.h)
  bool ring_align = false;               // exact mode with coarsen: vertices moved onto rows parallel to
                                         // the boundary (ring_align.h) instead of the isotropic remesh
  double ring_fine_short_ratio = 0.2;    // with ring_align: coarsening keeps edges near these (of L),
  double ring_fine_target_ratio = 0.45;  // fine enough for the levels' merges
  double ring_fine_split_ratio = 0.6;    // and coarser meshes are split to below this first
};

/// Per offset vertex, parallel to the offset mesh's vertex indices.
struct OffsetVertexData {
  Vec3 contact;                      // CC point on the design surface (the CL point is the mesh vertex)
  double interval_mm = 0;            // required interval L at the contact point
  double curvature_radius_mm = 0;    // signed R (+inf flat); new vertices: the smaller-|L| parent's
  bool concave_unreachable = false;  // R < 0 and |R| <= r: the ball cannot follow the surface here
};

struct RefineStats {
  std::size_t triangles_in = 0;
  std::size_t offset_vertices = 0;
  std::size_t offset_edges = 0;
  std::size_t offset_triangles = 0;
  double max_edge_over_interval = 0;  // contact distance / min(L_a, L_b) over all edges; <= 1 after refinement
  double p99_edge_over_interval = 0;
  double median_edge_over_interval = 0;
  double min_interval_mm = 0;
  double normals_curvature_s = 0;  // seconds per stage
  double offset_s = 0;
  double coarsen_s = 0;
  double remesh_s = 0;  // exact mode: remeshing towards the interval (remesh.h)
  double subdivide_s = 0;
  double exact_s = 0;
  double mesh_and_stats_s = 0;  // building the OpenMesh result and these statistics
  double total_s = 0;
  double peak_memory_mb = 0;           // process peak RSS (VmHWM) after the stage
  double paper_vs_exact_max_mm = 0;    // max distance from a paper CL point to the exact one at its (x, y):
                                       // exact mode: over the offset vertices (vertex + r n); paper mode with a
                                       // locator given: over every final vertex (offset and Loop positions)
  double offset_vs_exact_max_mm = 0;   // exact mode: over the offset vertices (vertex + r n) only
  std::size_t concave_flags = 0;       // design vertices whose most concave radius is within r (ball cannot fit)
  std::size_t vertices_added = 0;      // by subdivision
  std::size_t vertices_removed = 0;    // by coarsening
  std::size_t remesh_vertices_in = 0;  // exact mode: vertices before and after remeshing
  std::size_t remesh_vertices_out = 0;
  std::size_t ring_levels = 0;           // exact mode: levels (rows) of the ring alignment
  std::size_t ring_off_level_left = 0;   // vertices it could not move onto a level
  std::size_t generations = 0;           // subdivision passes over the triangle list
  std::size_t unreachable_vertices = 0;  // exact mode: CL points where the drop-cutter found no contact
  std::size_t contact_jump_edges = 0;    // edges left whole below the CL floor (triangle_list.h), not in max/p99
  std::size_t long_edges_left = 0;       // edges still over their interval (0 unless exact rounds ran out)
};

struct RefinedOffset {
  TriMesh offset_mesh;                        // vertex positions are CL points (ball centres), mm
  std::vector<OffsetVertexData> vertex_data;  // indexed by offset_mesh vertex index
  RefineStats stats;
};

/// Runs the whole stage on `design_mesh` (faces towards +Z). `locator` is required in exact mode (InputError
/// otherwise); in paper mode it is optional and only measures paper_vs_exact_max_mm (positions unchanged). Throws
/// InputError for bad radius/scallop and for a refinement that would exceed options.vertex_limit. Known limits: see
/// coarsen.h and local_loop.h.
RefinedOffset refine_offset_mesh(const TriMesh& design_mesh, const RefineOptions& options,
                                 const CutterLocator* locator);

/// Same, with the mesh branch's exact drop-cutter (built over design_mesh with radius options.radius_mm).
RefinedOffset refine_offset_mesh(const TriMesh& design_mesh, const RefineOptions& options,
                                 const DropCutter* drop_cutter);

/// Writes the refined offset mesh (CL points) as binary PLY with OpenMesh IO, atomically; RuntimeError on failure.
void export_offset_ply(const RefinedOffset& refined, const std::filesystem::path& path);

/// The statistics as one JSON object (keys as in RefineStats), for reports and benchmarks.
std::string refine_stats_json(const RefineStats& stats);

/// Tool tip of a CL point: centre - r z (programs are written in tool tip coordinates).
inline Vec3 tool_tip(Vec3 cl_point, double radius_mm) { return {cl_point.x, cl_point.y, cl_point.z - radius_mm}; }

}  // namespace engine
