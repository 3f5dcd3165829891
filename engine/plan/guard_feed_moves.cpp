#include "engine/plan/guard_feed_moves.h"

#include <algorithm>
#include <vector>

#include "common/parallel_for.h"

namespace engine {

GuardedMovesStats guard_feed_moves(ToolPath& path, const TipProbe& probe, const GougeGuardOptions& options) {
  std::vector<Move>& moves = path.moves();
  const std::size_t n = moves.size();
  std::vector<std::vector<Vec3>> inserted(n);
  std::vector<double> deepest(common::worker_slots(), 0.0);
  common::parallel_for(n, [&](std::size_t i, unsigned worker) {
    if (moves[i].kind != MoveKind::Feed) return;
    const Vec3 from = i == 0 ? path.start_tip_mm() : moves[i - 1].end_tip_mm;
    deepest[worker] = std::max(deepest[worker], refine_segment(probe, from, moves[i].end_tip_mm, options, inserted[i]));
  });

  GuardedMovesStats stats;
  stats.max_gouge_found_mm = *std::max_element(deepest.begin(), deepest.end());
  for (const auto& v : inserted) stats.inserted_points += v.size();
  if (stats.inserted_points == 0) return stats;
  std::vector<Move> out;
  out.reserve(n + stats.inserted_points);
  for (std::size_t i = 0; i < n; ++i) {
    Move m = moves[i];
    bool resume = m.resume_point;
    for (const Vec3& p : inserted[i]) {
      Move f = feed_to(p, m.feed_mm_per_min);
      f.resume_point = resume;
      resume = false;
      out.push_back(f);
    }
    m.resume_point = resume;
    out.push_back(m);
  }
  moves = std::move(out);
  return stats;
}

}  // namespace engine
