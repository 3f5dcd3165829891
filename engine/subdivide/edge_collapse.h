#pragma once
// EdgeCollapser: one guarded edge collapse on the offset (CL) mesh, shared by coarsening and remeshing.
// try_collapse(h) moves v = from(h) into u = to(h) (u keeps its position, so exact CL points stay exact) when
//   - the edge is short: edge_over_interval(u, v) < short_edge_ratio;
//   - every edge the collapse leaves at u stays <= target_ratio of its interval, by contact distance AND by CL
//     length (the CL bound keeps the chord sag round convex ridges, where contacts coincide, near h); an edge
//     that was already far longer (a needle's long side, which later splits shorten) may grow by kLongEdgeSlack;
//   - no face turns by more than max_normal_change_deg or degenerates (no fold-overs);
//   - OpenMesh's link condition holds; a boundary vertex moves only along its boundary and only when it lies
//     within boundary_tolerance_mm of the new boundary segment (the outline is kept).
// u inherits min(L_u, L_v), so a required interval never grows. The mesh's vertex i is the list's vertex i.
#include <cstddef>

#include "engine/core/tri_mesh.h"
#include "engine/subdivide/triangle_list.h"

namespace engine {

/// How much a ring edge already over the bound may grow in a collapse. Refusing every collapse next to a needle
/// (a CAD export's long thin facet) leaves its short sides to the splits, which turn each needle into more
/// needles (the vertex count triples a pass); merged first, the short sides reach the interval in a few passes.
inline constexpr double kLongEdgeSlack = 1.02;
/// An edge counts as a needle's long side when it is this many times over its bound; an edge just over it
/// (an interval that dropped on a noisy scan) keeps the strict rule.
inline constexpr double kNeedleEdgeOverBound = 2;

/// The measure an edge next to a collapse may have after it: `bound`, or a needle's side as long as before.
inline double allowed_after_collapse(double before, double bound) {
  return before > kNeedleEdgeOverBound * bound ? kLongEdgeSlack * before : bound;
}

struct CollapseRules {
  double short_edge_ratio = 0.5;
  double target_ratio = 0.9;
  double max_normal_change_deg = 20;
  double boundary_tolerance_mm = 0.002;
};

/// The measure the collapse and remesh rules bound: max(contact distance, CL distance) / min(L_a, L_b), with
/// `interval_a_mm` standing in for a's interval (a collapse may lower it).
double edge_measure(const TriangleList& list, std::uint32_t a, std::uint32_t b, double interval_a_mm);

class EdgeCollapser {
 public:
  EdgeCollapser(TriMesh& mesh, TriangleList& list, const CollapseRules& rules);
  /// Collapses h (from v into u) when every rule above allows it; true if it did.
  bool try_collapse(TriMesh::HalfedgeHandle h) { return is_short(h) && collapse_if_allowed(h); }
  /// The same, and only where `allowed(v, u)` also holds (asked after the cheap length test).
  template <class Allowed>
  bool try_collapse_where(TriMesh::HalfedgeHandle h, Allowed&& allowed) {
    return is_short(h) && allowed(mesh_.from_vertex_handle(h), mesh_.to_vertex_handle(h)) && collapse_if_allowed(h);
  }
  /// The length test alone: h is not deleted and edge_over_interval(u, v) < short_edge_ratio. It reads the
  /// edge's ends and their intervals only, and a collapse changes those only for the edges it leaves at u.
  /// Changes nothing (safe on several threads at once while nothing collapses).
  bool is_short(TriMesh::HalfedgeHandle h) const;

 private:
  bool collapse_if_allowed(TriMesh::HalfedgeHandle h);
  bool ring_edges_ok(TriMesh::VertexHandle v, TriMesh::VertexHandle u, double new_interval) const;
  bool faces_ok(TriMesh::VertexHandle v, TriMesh::VertexHandle u) const;
  bool boundary_move_ok(TriMesh::HalfedgeHandle h) const;

  TriMesh& mesh_;
  TriangleList& list_;
  CollapseRules rules_;
  double min_normal_dot_;
};

/// Renumbers the mesh's surviving vertices into `list` (attributes carried over) and keeps the surviving
/// triangles in their order; returns how many vertices went.
std::size_t rebuild_list(const TriMesh& mesh, TriangleList& list);

}  // namespace engine
