// `spiraldnc bench sim`: streams a generated program far larger than the reload buffer through a real
// simulator process (this executable's `sim --once`) and reports throughput and the simulator's peak memory,
// which must stay bounded whatever the program's size. One JSON line on stdout (docs/benchmarks.md).
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <termios.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "app/commands/bench/bench_report.h"
#include "app/commands/bench/bench_table.h"
#include "common/atomic_file.h"
#include "common/child_process.h"
#include "common/error.h"

namespace app {
namespace {

struct SimBenchArgs {
  double megabytes = 200;
  int baud = 100000000;          // the wire model's rate: high, so the run measures the simulator, not the line
  std::string mode = "execute";  // receive: blocks checked, not timed (no flow control needed)
  double speed = 1000;           // 0.2 mm blocks at F3000 run at about 7.5 MB/s: the buffer stays full
};

// A dense finishing-like path: a spiral of 0.2 mm segments on a dome, one G1 block per point.
class ProgramGenerator {
 public:
  explicit ProgramGenerator(std::size_t target_bytes) : target_(target_bytes) {}
  // Appends the next lines to `out` (about `chunk` bytes); false when the program is complete.
  bool next(std::string& out, std::size_t chunk) {
    out.clear();
    if (produced_ == 0)
      out = "%_N_BENCH_MPF\n;$PATH=/_N_MPF_DIR\nG90 G17 G71 G94\nT1 D1\nS12000 M3\nG0 X0 Y0 Z10\nG1 Z0 F3000\n";
    char line[80];
    while (out.size() < chunk && produced_ + out.size() < target_) {
      const double r = 5 + std::fmod(i_ * 0.002, 90.0);
      const double a = i_ * 0.2 / r;
      const double x = r * std::cos(a), y = r * std::sin(a);
      const double depth = 100.0 - std::sqrt(std::max(0.0, 100.0 * 100.0 - r * r));  // a dome of radius 100
      const int n = std::snprintf(line, sizeof line, "X%.3f Y%.3f Z%.3f\n", x, y, -depth);
      out.append(line, static_cast<std::size_t>(n));
      ++i_;
    }
    if (produced_ + out.size() >= target_ && !ended_) {
      out += "G0 Z10\nM5\nM30\n\x1a";
      ended_ = true;
    }
    produced_ += out.size();
    blocks_ = i_;
    return !out.empty();
  }
  std::size_t blocks() const { return blocks_; }

 private:
  std::size_t target_;
  std::size_t produced_ = 0;
  std::size_t i_ = 0;
  std::size_t blocks_ = 0;
  bool ended_ = false;
};

int run_sim_bench(const SimBenchArgs& a) {
  if (!(a.megabytes > 0)) throw common::InputError("--megabytes must be positive");
  const auto dir = std::filesystem::temp_directory_path() / ("spiraldnc-bench-sim-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto report = dir / "report.json";
  common::ChildProcess sim(common::ChildProcess::self_binary(),
                           {"-q", "sim", "--once", "--any-baud", "--mode", a.mode, "--baud", std::to_string(a.baud),
                            "--speed", std::to_string(a.speed), "--report", report.string()});
  const std::string line = sim.read_line(10);
  sim.close_stdout();
  if (line.rfind("port: ", 0) != 0) throw common::RuntimeError("bench sim: no port line from the simulator");
  const int fd = ::open(line.substr(6).c_str(), O_RDWR | O_NOCTTY);
  if (fd < 0) throw common::RuntimeError("bench sim: cannot open " + line.substr(6));
  termios tio{};
  ::tcgetattr(fd, &tio);
  ::cfmakeraw(&tio);
  tio.c_iflag |= IXON;  // the kernel obeys the control's XOFF
  ::tcsetattr(fd, TCSANOW, &tio);

  const BenchClock timer;
  ProgramGenerator gen(static_cast<std::size_t>(a.megabytes * 1e6));
  std::string chunk;
  std::size_t sent = 0;
  bool lost = false;
  while (!lost && gen.next(chunk, 64 * 1024)) {
    std::size_t off = 0;
    while (off < chunk.size()) {
      const ssize_t n = ::write(fd, chunk.data() + off, chunk.size() - off);
      if (n <= 0) {
        lost = true;
        break;
      }
      off += static_cast<std::size_t>(n);
    }
    sent += off;
  }
  ::close(fd);
  const int sim_exit = sim.wait(600);
  const double seconds = timer.wall_s();
  const auto r = nlohmann::json::parse(common::read_file(report));
  std::filesystem::remove_all(dir);
  const nlohmann::json j = {{"bench", "sim"},
                            {"mode", a.mode},
                            {"program_bytes", sent},
                            {"blocks", gen.blocks()},
                            {"seconds", seconds},
                            {"bytes_per_s", per_second(static_cast<double>(sent), seconds)},
                            {"sim_peak_rss_kb", sim.usage().peak_rss_kb},
                            {"sim_cpu_s", sim.usage().cpu_s},
                            {"sim_exit", sim_exit},
                            {"state", r["state"]},
                            {"bytes_received", r["bytes_received"]},
                            {"motion_blocks", r["motion_blocks"]},
                            {"overflows", r["overflows"]},
                            {"alarms", r["alarms"]},
                            {"buffer_max_level_bytes", r["buffer"]["max_level_bytes"]},
                            {"line_lost", lost}};
  print_bench_line(j);
  return r["state"] == "done" && !lost ? common::kExitOk : common::kExitRuntime;
}

}  // namespace

void add_sim_bench(CLI::App& bench, CommandTable& table) {
  register_bench<SimBenchArgs>(
      bench, table, "sim", "Simulator memory and rate on a large program",
      [](CLI::App& c, SimBenchArgs& a) {
        c.add_option("--megabytes", a.megabytes, "Size of the generated program (MB; default 200)");
        c.add_option("--baud", a.baud, "Wire rate given to the simulator (default 100000000)");
        c.add_option("--speed", a.speed, "Simulator --speed (default 1000)");
        c.add_option("--mode", a.mode, "Simulator --mode: execute (default) or receive")
            ->check(CLI::IsMember({"execute", "receive"}));
      },
      run_sim_bench);
}

}  // namespace app
