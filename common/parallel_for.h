#pragma once
// The one way the engine runs a loop in parallel: oneTBB's task pool, capped for the whole process by
// common::ThreadLimit (`--threads N`). Chunks are handed out as workers come free, so rows of different cost
// (steep against flat, long needles against small facets) balance without any split written here.
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace common {

/// Slots for per-worker partial results (a running maximum, found points): every `worker` parallel_for passes
/// is below this. Combine the slots after the loop; the sum or maximum of them does not depend on the split.
inline unsigned worker_slots() { return static_cast<unsigned>(tbb::this_task_arena::max_concurrency()); }

/// Runs body(i, worker) for every i in [0, n), `grain` indices at a time, on the task pool; the calling thread
/// takes part. body must be safe to run on several threads at once; `worker` < worker_slots() names the thread
/// running it (no two running bodies share one). Returns when every index is done; an exception in a body is
/// rethrown here.
template <class Body>
void parallel_for(std::size_t n, Body&& body, std::size_t grain = 256) {
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, grain), [&](const tbb::blocked_range<std::size_t>& range) {
    const auto worker = static_cast<unsigned>(tbb::this_task_arena::current_thread_index());
    for (std::size_t i = range.begin(); i != range.end(); ++i) body(i, worker);
  });
}

/// A scatter whose sums must not depend on the thread count: result = compute(i) for every i on the task pool,
/// then apply(i, result) on the calling thread in increasing i, `block` indices at a time (so at most `block`
/// results are held). Each element then receives its additions in the same order as a serial loop gives
/// them, bit for bit, while the costly part (compute) runs on every core.
template <class Result, class Compute, class Apply>
void parallel_compute_ordered_apply(std::size_t n, Compute&& compute, Apply&& apply, std::size_t block = 1 << 16) {
  std::vector<Result> results(std::min(n, block));
  for (std::size_t begin = 0; begin < n; begin += block) {
    const std::size_t count = std::min(block, n - begin);
    parallel_for(count, [&](std::size_t k, unsigned) { results[k] = compute(begin + k); });
    for (std::size_t k = 0; k < count; ++k) apply(begin + k, results[k]);
  }
}

/// Stable compaction on the task pool: the indices i in [0, n) with keep(i), in increasing order, numbered
/// 0, 1, ... Blocks of `block` indices (never the thread count) are counted on every core, then resize(total)
/// is called on the calling thread, then put(i, slot) for every kept i, each block on one thread. keep is
/// called twice per index and must give the same answer both times.
template <class Keep, class Resize, class Put>
void parallel_compact(std::size_t n, Keep&& keep, Resize&& resize, Put&& put, std::size_t block = 1 << 15) {
  const std::size_t blocks = (n + block - 1) / block;
  std::vector<std::size_t> offset(blocks + 1, 0);
  parallel_for(
      blocks,
      [&](std::size_t b, unsigned) {
        std::size_t kept = 0;
        for (std::size_t i = b * block; i < std::min(n, (b + 1) * block); ++i) kept += keep(i) ? 1 : 0;
        offset[b + 1] = kept;
      },
      1);
  for (std::size_t b = 0; b < blocks; ++b) offset[b + 1] += offset[b];
  resize(offset[blocks]);
  parallel_for(
      blocks,
      [&](std::size_t b, unsigned) {
        std::size_t slot = offset[b];
        for (std::size_t i = b * block; i < std::min(n, (b + 1) * block); ++i)
          if (keep(i)) put(i, slot++);
      },
      1);
}

}  // namespace common
