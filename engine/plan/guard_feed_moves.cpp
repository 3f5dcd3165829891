#include "engine/plan/guard_feed_moves.h"

#include <algorithm>
#include <thread>
#include <vector>

namespace engine {

GuardedMovesStats guard_feed_moves(ToolPath& path, const TipProbe& probe, const GougeGuardOptions& options,
                                   unsigned threads) {
  std::vector<Move>& moves = path.moves();
  const std::size_t n = moves.size();
  std::vector<std::vector<Vec3>> inserted(n);
  std::vector<double> deepest(std::max(1u, threads), 0.0);
  constexpr std::size_t kChunk = 256;  // interleaved chunks balance rows of different cost
  auto work = [&](unsigned worker) {
    for (std::size_t first = worker * kChunk; first < n; first += static_cast<std::size_t>(threads) * kChunk) {
      for (std::size_t i = first; i < std::min(n, first + kChunk); ++i) {
        if (moves[i].kind != MoveKind::Feed) continue;
        const Vec3 from = i == 0 ? path.start_tip_mm() : moves[i - 1].end_tip_mm;
        deepest[worker] =
            std::max(deepest[worker], refine_segment(probe, from, moves[i].end_tip_mm, options, inserted[i]));
      }
    }
  };
  threads = std::max(1u, threads);
  std::vector<std::thread> pool;
  for (unsigned w = 1; w < threads; ++w) pool.emplace_back(work, w);
  work(0);
  for (auto& t : pool) t.join();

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
