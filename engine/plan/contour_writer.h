#pragma once
// ContourWriter: the moves of the level-based strategies (contour, spiral) from their rows: each point one
// feed step (PathWriter guards every segment in exact mode), the coverage spurs out and back after their
// points, a row entered by one feed step where it lies within an interval of the tool, by a feed over the
// surface along a given chain of CL points, or by a retract and re-entry otherwise. Internal to engine/plan.
#include <cstddef>
#include <optional>
#include <vector>

#include "engine/plan/contour_planner.h"
#include "engine/plan/contour_rows.h"
#include "engine/plan/path_writer.h"

namespace engine {

class ContourWriter {
 public:
  /// Counts rows, spurs, CL points and the largest step into `out` (which must outlive the writer).
  ContourWriter(const PathSettings& settings, ContourToolPath& out);

  /// Cuts the closed loop `row` once round from its point `start`, its spurs after their points.
  void walk(const ContourRow& row, std::size_t start);
  /// Cuts the open row `row` from its first point to its last, its spurs after their points.
  void walk_open(const ContourRow& row);

  struct Entry {
    std::size_t overrun = 0;  // points cut again along the last row first (0: from where the tool is)
    std::size_t start = 0;    // the point of the next row entered
  };
  /// How the closed loop `next` is reached by one feed step: from the tool, or after cutting on along the row
  /// just cut for at most kOverrunIntervals, or as far as the plunge a retract would need (no longer path,
  /// and faster at the plunge feed); none when neither reaches it.
  std::optional<Entry> feed_entry(const ContourRow& next) const;
  /// No entry feed_entry() finds lies farther from the tool than this (the overrun, its last step and the
  /// entry step, none longer than `largest_interval_mm`).
  double entry_reach_mm(double largest_interval_mm) const;
  /// Cuts on along the last row as `e` says.
  void overrun(const Entry& e);
  /// Feeds from the tool along `chain` (CL points on the surface, the last one a row's first point, which
  /// the next walk enters by one step): one surface link instead of a retract.
  void link(const std::vector<ContourPoint>& chain);

  bool started() const { return writer_.started(); }
  const ContourPoint& at() const { return at_; }
  /// True when `a` and `b` are one feed step apart (within the smaller interval, contact and CL distance).
  static bool within_step(const ContourPoint& a, const ContourPoint& b);
  ToolPath finish();

 private:
  double longest_overrun_mm() const;
  void enter(const ContourPoint& p);
  void visit_spurs(const ContourRow& row, std::size_t i);
  void feed(const ContourPoint& p, bool row_start);
  PathWriter writer_;
  PathSettings settings_;
  ContourToolPath& out_;
  ContourPoint at_;
  const ContourRow* last_row_ = nullptr;
  std::size_t last_index_ = 0;
};

/// The index of the point of `row` nearest `from` (CL distance).
std::size_t nearest_point(const ContourRow& row, const Vec3& from);

}  // namespace engine
