#pragma once
// PathMerger: a MoveSink filter that makes programs compact before they are written. Consecutive G1 moves at
// one feed are merged while every dropped point lies within `chord_tolerance_mm` of the merged segment; with
// `fit_arcs`, runs of points in one Z-plane (or on a helix) become a G2/G3 when all points and the chords
// between them stay within the same tolerance of the arc. Every merged segment or arc is re-checked with the
// SegmentGuard (when one is given); a refused merge is split at its middle point and retried, down to the
// original segments, which are trusted (they come from the planner with its gouge guarantee).
//
//     A ---- P1 ---- P2 ---- P3 ---- Q      dropped P1..P3: |Pi - segment AQ| <= tol, and guard(A, Q)
//     A ------------------------------ Q
//
// Moves flagged resume_point, rapids, arcs and feed changes end a run; their start points are kept exactly.
// Runs are merged independently of each other: finished runs are held in a batch of up to `max_batch_points`
// points, merged on the task pool and written in order as each is done (the writer overlaps the merging of the
// runs after it), so the program is the same on any number of threads. Memory: the batch and one run.
#include <cstddef>
#include <vector>

#include "engine/gcode/segment_guard.h"
#include "engine/toolpath/move_sink.h"

namespace engine {

struct MergeOptions {
  double chord_tolerance_mm = 0.002;
  bool fit_arcs = false;
  double arc_radius_min_mm = 0.5;   // smaller fitted circles are refused (noise, not geometry)
  double arc_radius_max_mm = 5000;  // larger ones are left as lines (I J K would lose precision)
  std::size_t max_run_points = 4096;
  std::size_t max_batch_points = 1 << 16;  // points held in finished runs before they are merged and written
  std::size_t max_span_points = 400;       // points one merged segment or arc may replace (bounds the O(n*span) cost)
  const SegmentGuard* guard = nullptr;     // nullptr: no gouge re-check (only for paths with no surface); called
                                           // from several threads at once
};

struct MergeStats {
  std::size_t moves_in = 0;
  std::size_t moves_out = 0;
  std::size_t arcs_out = 0;
  std::size_t guard_checks = 0;
  std::size_t guard_refusals = 0;  // merges refused by the guard (then split)
};

class PathMerger : public MoveSink {
 public:
  /// `downstream` receives the merged moves, in order and one call at a time, though not always on the thread that
  /// calls move() or end() (a worker of the pool may write a run it has merged); it must outlive the merger.
  PathMerger(MoveSink& downstream, MergeOptions options);

  void begin(const Vec3& start_tip_mm) override;
  void move(const Move& m) override;
  void end() override;

  const MergeStats& stats() const { return stats_; }

 private:
  // A finished run of feed moves (run[0] its anchor), or one move that passes through unmerged.
  struct Held {
    std::vector<Move> run;
    Move passed;
  };
  void close_run();
  void flush_batch();
  void emit(const Move& m);

  MoveSink& downstream_;
  MergeOptions options_;
  MergeStats stats_;
  Vec3 position_;          // tip at the end of the last move received
  std::vector<Move> run_;  // the run being filled: run_[0] is the anchor (its end_tip_mm is the run's start)
  std::vector<Held> batch_;
  std::size_t batch_points_ = 0;
};

/// Distance from `p` to the segment a-b (mm).
double distance_to_segment_mm(const Vec3& p, const Vec3& a, const Vec3& b);

}  // namespace engine
