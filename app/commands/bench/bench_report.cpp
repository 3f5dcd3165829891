#include "app/commands/bench/bench_report.h"

#include <sys/resource.h>

#include <iostream>

namespace app {

double process_cpu_seconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const auto seconds = [](const timeval& t) {
    return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec);
  };
  return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

BenchClock::BenchClock() : wall_start_(std::chrono::steady_clock::now()), cpu_start_s_(process_cpu_seconds()) {}

double BenchClock::wall_s() const { return seconds_since(wall_start_); }

double BenchClock::cpu_s() const { return process_cpu_seconds() - cpu_start_s_; }

double per_second(double count, double seconds) { return seconds > 0 ? count / seconds : 0.0; }

void print_bench_line(const nlohmann::json& figures) { std::cout << figures.dump() << std::endl; }

void print_bench_line(const nlohmann::ordered_json& figures) { std::cout << figures.dump() << std::endl; }

}  // namespace app
