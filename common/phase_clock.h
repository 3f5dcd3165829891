#pragma once
// PhaseClock: where a long stage spends its time, at debug level (`-v`). Each lap logs the wall time since the
// last lap beside the CPU time of all the process's threads over it: on a shared machine other processes
// inflate the wall time, and CPU over wall shows how well the phase used the cores.
#include <chrono>
#include <string>

namespace common {

class PhaseClock {
 public:
  /// Laps are logged as "<prefix>: <phase> W s (cpu C s)".
  explicit PhaseClock(std::string prefix);
  /// Logs the phase that just ended and returns its wall seconds.
  double lap(const char* phase);

 private:
  static double cpu_seconds();
  std::string prefix_;
  std::chrono::steady_clock::time_point last_;
  double last_cpu_;
};

}  // namespace common
