#pragma once
// How many cores the computing stages may use. Every parallel loop of the engine (drop-cutter, remesh, exact
// snap, the gouge guard, the Z-map, verify, the mesh analysis) runs on oneTBB's one task pool; this caps that
// pool for the whole process, as `--threads N` asks. Nothing else in the code names a thread count.
#include <memory>

namespace common {

/// While alive, at most `threads` threads run the process's parallel work (0: every core). The cap is the
/// process's, not the scope's: create one in main() after parsing, or one per test that needs a fixed count.
class ThreadLimit {
 public:
  explicit ThreadLimit(unsigned threads);
  ~ThreadLimit();
  ThreadLimit(const ThreadLimit&) = delete;
  ThreadLimit& operator=(const ThreadLimit&) = delete;

 private:
  struct Control;
  std::unique_ptr<Control> control_;
};

/// Threads a parallel stage may use right now: the smallest live ThreadLimit, or every core.
unsigned worker_threads();

/// The cores of this machine (at least 1), the default of every --threads.
unsigned machine_cores();

}  // namespace common
