#pragma once
// SpiralState: the paper's working data while rows are found (Sec. 3): the "used" indicator of every offset
// vertex, the Former Point (latest CL position) and the Former Row (latest row, or after a corner escape the
// used ends of the edges between used and unused vertices). Kept beside it, for the choice among several
// qualifying edges and for the corner-escape scan: each vertex's count of unused neighbours and the list of
// vertices still unused.
#include <optional>
#include <vector>

#include "engine/plan/cl_graph.h"

namespace engine {

/// One row of the spiral: CL vertices in cutting order and how the tool gets to its first vertex.
enum class RowEntry : std::uint8_t {
  FromSafeHeight,  // first row of the job or of a new connected area: rapid above it, plunge
  EdgeStep,        // one offset-mesh edge from the previous row's last vertex (no retract)
  CornerEscape,    // retract to safe height above the last vertex, rapid above the start, re-enter
};

struct PlannedRow {
  std::vector<VertexId> vertices;
  RowEntry entry = RowEntry::EdgeStep;
  bool boundary = false;  // the first row of an area (its boundary loop)
};

class SpiralState {
 public:
  explicit SpiralState(const CLGraph& graph);

  const CLGraph& graph() const { return graph_; }
  bool used(VertexId v) const { return used_[v] != 0; }
  /// Sets the "used" indicator, updates the neighbours' unused counts and the unused list.
  void mark_used(VertexId v);
  std::uint32_t unused_neighbours(VertexId v) const { return unused_neighbours_[v]; }
  std::size_t unused_left() const { return unused_list_.size(); }
  const std::vector<VertexId>& unused_list() const { return unused_list_; }
  /// Unused vertices of connected area `a`.
  std::size_t unused_in_area(std::uint32_t a) const { return unused_in_area_[a]; }

  /// Replaces the Former Row by `row` (the paper's "overlaying the previous Former Row data").
  void set_former_row(const std::vector<VertexId>& row);
  bool in_former_row(VertexId v) const { return former_mark_[v] == former_generation_; }
  /// True when `v` is joined to a vertex of the Former Row through one edge.
  bool touches_former_row(VertexId v) const;

  std::optional<VertexId> former_point() const { return former_point_; }
  void set_former_point(VertexId v) { former_point_ = v; }

 private:
  const CLGraph& graph_;
  std::vector<std::uint8_t> used_;
  std::vector<std::uint32_t> unused_neighbours_;
  std::vector<VertexId> unused_list_;
  std::vector<std::uint32_t> position_in_unused_list_;
  std::vector<std::size_t> unused_in_area_;
  std::vector<std::uint32_t> former_mark_;
  std::uint32_t former_generation_ = 1;
  std::optional<VertexId> former_point_;
};

/// Among the unused neighbours of the Former Point that pass `qualifies`, the one the row should take: the
/// paper takes the first edge of the edge list; we take the candidate with the fewest unused neighbours left
/// (it hugs the Former Row and leaves no islands behind), then the straightest continuation of the step from
/// `previous` (if any). Returns nothing when no neighbour qualifies.
template <class Qualifies>
std::optional<VertexId> choose_next_vertex(const SpiralState& state, VertexId former_point,
                                           std::optional<VertexId> previous, Qualifies qualifies);

}  // namespace engine

#include "engine/plan/spiral_state_choice.h"
