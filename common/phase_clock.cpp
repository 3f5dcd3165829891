#include "common/phase_clock.h"

#include <ctime>
#include <utility>

#include <spdlog/spdlog.h>

namespace common {

PhaseClock::PhaseClock(std::string prefix)
    : prefix_(std::move(prefix)), last_(std::chrono::steady_clock::now()), last_cpu_(cpu_seconds()) {}

double PhaseClock::lap(const char* phase) {
  const auto now = std::chrono::steady_clock::now();
  const double cpu = cpu_seconds();
  const double wall = std::chrono::duration<double>(now - last_).count();
  spdlog::debug("{}: {} {:.3f} s (cpu {:.3f} s)", prefix_, phase, wall, cpu - last_cpu_);
  last_ = now;
  last_cpu_ = cpu;
  return wall;
}

double PhaseClock::cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

}  // namespace common
