#pragma once
// CLGraph: the offset (cutter-location) mesh reduced to what the spiral planner walks: the CL point of every
// vertex (ball centre, mm), its neighbours along mesh edges (compressed rows), the ordered boundary loops and
// the connected area of every vertex. Built once from the TriMesh; read-only afterwards.
//
//   offsets_[v] .. offsets_[v+1]  ->  neighbours_[...]   (every edge appears in both rows)
//   boundary_loops_[k]            ->  vertices of loop k in walking order (boundary halfedge order)
#include <cstdint>
#include <vector>

#include "engine/core/vec3.h"
#include "engine/core/tri_mesh.h"

namespace engine {

using VertexId = std::uint32_t;

class CLGraph {
 public:
  /// Builds the graph of `offset_mesh` (vertex positions are CL points). Isolated vertices (no face) are kept
  /// as areas of one vertex; deleted vertices, edges and faces (status flag) are left out, indices unchanged. Known
  /// limit: non-manifold input is taken as OpenMesh stored it.
  explicit CLGraph(const TriMesh& offset_mesh);

  std::size_t vertex_count() const { return cl_mm_.size(); }
  const Vec3& cl_mm(VertexId v) const { return cl_mm_[v]; }
  /// The neighbours of `v` along mesh edges, as a [begin, end) pointer range.
  const VertexId* neighbours_begin(VertexId v) const { return neighbours_.data() + offsets_[v]; }
  const VertexId* neighbours_end(VertexId v) const { return neighbours_.data() + offsets_[v + 1]; }
  std::uint32_t degree(VertexId v) const { return offsets_[v + 1] - offsets_[v]; }
  /// True when `a` and `b` are joined by an edge (linear in the degree of `a`).
  bool adjacent(VertexId a, VertexId b) const;
  bool on_boundary(VertexId v) const { return on_boundary_[v] != 0; }
  /// False for a vertex the mesh marks deleted (left in place by a collapse): it is no CL position.
  bool present(VertexId v) const { return present_[v] != 0; }
  std::size_t present_count() const { return present_count_; }

  /// Boundary loops in walking order; a loop's consecutive vertices (and last-first) share a boundary edge.
  const std::vector<std::vector<VertexId>>& boundary_loops() const { return boundary_loops_; }
  /// Connected area of each vertex (0 .. area_count()-1) and the loops that bound each area.
  std::uint32_t area_of(VertexId v) const { return area_[v]; }
  std::uint32_t area_count() const { return area_count_; }
  const std::vector<std::vector<std::uint32_t>>& loops_of_area() const { return loops_of_area_; }
  /// Number of undirected edges.
  std::size_t edge_count() const { return neighbours_.size() / 2; }

 private:
  void find_areas();
  std::vector<Vec3> cl_mm_;
  std::vector<std::uint32_t> offsets_;
  std::vector<VertexId> neighbours_;
  std::vector<std::uint8_t> on_boundary_;
  std::vector<std::uint8_t> present_;
  std::size_t present_count_ = 0;
  std::vector<std::vector<VertexId>> boundary_loops_;
  std::vector<std::uint32_t> area_;
  std::uint32_t area_count_ = 0;
  std::vector<std::vector<std::uint32_t>> loops_of_area_;
};

}  // namespace engine
