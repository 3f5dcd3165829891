#pragma once
// ToolPath: the planned program as a sequence of tool-tip moves, plus what the planner knew about it.
// It is itself a MoveSink (the planner writes into it) and replays into any other sink.
#include <string>
#include <vector>

#include "engine/toolpath/move_sink.h"

namespace engine {

struct ToolPathTotals {
  double feed_length_mm = 0;
  double rapid_length_mm = 0;
  std::size_t feed_moves = 0;
  std::size_t rapid_moves = 0;
  std::size_t resume_points = 0;
  /// Time at the programmed feeds plus rapids at `rapid_mm_per_min` (no acceleration modelled).
  double machining_time_s = 0;
};

class ToolPath : public MoveSink {
 public:
  ToolPath() = default;
  explicit ToolPath(Vec3 start_tip_mm) : start_tip_mm_(start_tip_mm) {}

  // From MoveSink
  void begin(const Vec3& start_tip_mm) override {
    start_tip_mm_ = start_tip_mm;
    moves_.clear();
  }
  void move(const Move& m) override { moves_.push_back(m); }

  /// Feeds begin(), every move and end() into `sink`.
  void replay(MoveSink& sink) const;

  /// Lengths, counts and time; arcs are measured along the arc (helix for a Z change).
  ToolPathTotals totals(double rapid_mm_per_min) const;

  const Vec3& start_tip_mm() const { return start_tip_mm_; }
  const std::vector<Move>& moves() const { return moves_; }
  std::vector<Move>& moves() { return moves_; }

 private:
  Vec3 start_tip_mm_;
  std::vector<Move> moves_;
};

/// Joints between cutting moves (feeds and arcs after the plunge that follows each rapid) where the path turns
/// by more than `degrees`, each direction taken over at least `min_chord_mm` of path so that the short steps
/// a gouge guard inserts do not count as turns. Arcs are judged by their chords.
std::size_t count_sharp_turns(const ToolPath& path, double degrees, double min_chord_mm = 0.02);

/// Length of one move from `from` (arc length for G2/G3, helical when Z changes).
double move_length_mm(const Vec3& from, const Move& m);

}  // namespace engine
