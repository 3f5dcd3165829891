#include "app/commands/bench/bench_report.h"

#include <sys/resource.h>

#include <cstdio>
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

std::string bench_program_of(std::size_t bytes) {
  std::string p =
      "%_N_BENCH_MPF\n;$PATH=/_N_MPF_DIR\nG90 G17 G71 G94\nT1 D1\nS12000 M3\nG0 Z10\nG0 X0 Y0\nG1 Z0 F300\n";
  char line[64];
  for (int i = 0; p.size() < bytes; ++i) {
    std::snprintf(line, sizeof line, "X%.3f Y%.3f Z%.3f\n", (i % 50) * 0.2, (i / 50) * 0.2, -0.1 * (i % 3));
    p += line;
  }
  return p + "G0 Z10\nM5\nM30\n";
}

}  // namespace app
