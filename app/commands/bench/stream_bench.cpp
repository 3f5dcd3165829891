// `spiraldnc bench stream`: line efficiency and CPU of the streamer per baud rate, against the controller
// simulator (`spiraldnc sim --once`, a separate process on a real pty). One JSON line per baud on stdout:
//   {"baud":115200,"bytes":...,"seconds":...,"line_efficiency":0.99,"cpu_percent":1.2,"xoff":0}
// The simulator executes at --speed 1000 so its buffer never fills: the figure is the line, not the control.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "app/commands/bench/bench_report.h"
#include "app/commands/bench/bench_table.h"
#include "common/child_process.h"
#include "common/error.h"
#include "dnc/stream/stream_request.h"

namespace app {
namespace {

struct BenchOptions {
  std::vector<int> bauds{9600, 19200, 38400, 115200};
  double seconds = 3;  // of line time per baud
};

int run(const BenchOptions& o) {
  const auto dir = std::filesystem::temp_directory_path() / ("spiraldnc-bench-stream-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  for (const int baud : o.bauds) {
    dnc::StreamRequest request;
    request.port = common::default_port_profile();
    request.port.baud = baud;
    request.machine = common::default_machine_profile();
    request.program = dir / ("BENCH" + std::to_string(baud) + ".MPF");
    std::ofstream(request.program) << bench_program_of(
        static_cast<std::size_t>(request.port.line_bytes_per_s() * o.seconds));
    request.journal = request.program.string() + ".journal";
    std::filesystem::remove(request.journal);
    request.progress = dnc::ProgressStyle::None;
    common::ChildProcess sim(common::ChildProcess::self_binary(),
                             {"-q", "sim", "--once", "--baud", std::to_string(baud), "--speed", "1000"});
    const std::string port_line = sim.read_line(10);
    if (port_line.rfind("port: ", 0) != 0)
      throw common::RuntimeError("bench stream: the simulator printed '" + port_line + "'");
    request.device = port_line.substr(6);
    const dnc::StreamOutcome out = dnc::run_stream(request);
    sim.wait(10);
    const nlohmann::json j = {{"baud", baud},
                              {"status", dnc::to_string(out.status)},
                              {"bytes", out.wire_bytes},
                              {"seconds", out.seconds},
                              {"line_bytes_per_s", request.port.line_bytes_per_s()},
                              {"bytes_per_s", out.bytes_per_s},
                              {"line_efficiency", out.line_efficiency},
                              {"cpu_s", out.cpu_s},
                              {"cpu_percent", 100.0 * per_second(out.cpu_s, out.seconds)},
                              {"xoff", out.xoff_count}};
    print_bench_line(j);
  }
  std::filesystem::remove_all(dir);
  return common::kExitOk;
}

}  // namespace

void add_stream_bench(CLI::App& bench, CommandTable& table) {
  register_bench<BenchOptions>(
      bench, table, "stream", "Streaming efficiency and CPU per baud rate (against the simulator)",
      [](CLI::App& c, BenchOptions& o) {
        c.add_option("--baud", o.bauds, "Baud rates to measure (repeatable)");
        c.add_option("--seconds", o.seconds, "Line time per baud rate (program size = line rate x seconds)");
      },
      run);
}

}  // namespace app
