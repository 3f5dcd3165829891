#include "common/thread_limit.h"

#include <tbb/global_control.h>

#include <thread>

namespace common {

struct ThreadLimit::Control {
  explicit Control(unsigned threads) : cap(tbb::global_control::max_allowed_parallelism, threads) {}
  tbb::global_control cap;
};

ThreadLimit::ThreadLimit(unsigned threads) {
  if (threads > 0) control_ = std::make_unique<Control>(threads);
}

ThreadLimit::~ThreadLimit() = default;

unsigned worker_threads() {
  return static_cast<unsigned>(tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism));
}

unsigned machine_cores() { return std::max(1u, std::thread::hardware_concurrency()); }

}  // namespace common
