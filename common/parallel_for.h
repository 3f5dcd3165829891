#pragma once
// The one way the engine runs a loop in parallel: oneTBB's task pool, capped for the whole process by
// common::ThreadLimit (`--threads N`). Chunks are handed out as workers come free, so rows of different cost
// (steep against flat, long needles against small facets) balance without any split written here.
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_pipeline.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cstddef>
#include <utility>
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
/// and apply(i, result) for every i in increasing order, one call at a time. Each element then receives its
/// additions in the same order as a serial loop gives them, bit for bit, while the costly part (compute) runs on
/// every core. The indices go through a pipeline in chunks of `chunk`: apply works through chunk k while later
/// chunks are computed, and at most a few chunks per core of results are held. compute must not read what apply
/// writes; apply may run on any thread of the pool (never two at once).
///
///     chunk:    0        1        2        3  ...
///     compute:  [worker] [worker] [worker] [worker]     any order, on every core
///     apply:    [0] -> [1] -> [2] -> [3]                in order, overlapping the computes after it
template <class Result, class Compute, class Apply>
void parallel_compute_ordered_apply(std::size_t n, Compute&& compute, Apply&& apply, std::size_t chunk = 1 << 12) {
  if (n == 0) return;
  chunk = std::max<std::size_t>(chunk, 1);
  const std::size_t chunks = (n + chunk - 1) / chunk;
  // The chunks in flight are consecutive (they enter and leave in order) and at most `tokens` of them, so
  // chunk c owns slot c % tokens until it is applied.
  const std::size_t tokens = std::min<std::size_t>(chunks, 2 * std::size_t{worker_slots()});
  std::vector<std::vector<Result>> slots(tokens);
  std::size_t next = 0;
  const auto range_of = [&](std::size_t c) { return std::pair{c * chunk, std::min(n, (c + 1) * chunk)}; };
  const auto next_chunk = [&](tbb::flow_control& flow) -> std::size_t {
    if (next == chunks) flow.stop();
    return next++;
  };
  const auto compute_chunk = [&](std::size_t c) {
    const auto [begin, end] = range_of(c);
    std::vector<Result>& results = slots[c % tokens];
    results.clear();
    for (std::size_t i = begin; i < end; ++i) results.push_back(compute(i));
    return c;
  };
  const auto apply_chunk = [&](std::size_t c) {
    const auto [begin, end] = range_of(c);
    const std::vector<Result>& results = slots[c % tokens];
    for (std::size_t i = begin; i < end; ++i) apply(i, results[i - begin]);
  };
  using tbb::filter_mode;
  tbb::parallel_pipeline(tokens, tbb::make_filter<void, std::size_t>(filter_mode::serial_in_order, next_chunk) &
                                     tbb::make_filter<std::size_t, std::size_t>(filter_mode::parallel, compute_chunk) &
                                     tbb::make_filter<std::size_t, void>(filter_mode::serial_in_order, apply_chunk));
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
