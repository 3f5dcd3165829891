// `spiraldnc bench receive`: a program the control sends (the simulator in send mode, a separate process on a
// real pty, paced at the line rate) received and stored; one JSON line:
//   {"baud":115200,"bytes":1000049,"seconds":86.8,"line_fraction":1.0,"identical":true,...}
// `identical` compares the stored file with the sent one after normalising line ends.
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "app/commands/bench/bench_report.h"
#include "app/commands/bench/bench_table.h"
#include "common/child_process.h"
#include "common/atomic_file.h"
#include "common/error.h"
#include "common/machine_profile.h"
#include "dnc/receive/receive_job.h"

namespace app {
namespace {

struct BenchOptions {
  std::size_t bytes = 1'000'000;
  int baud = 115200;
};

int run(const BenchOptions& o) {
  if (!common::is_standard_baud(o.baud))
    throw common::InputError("--baud " + std::to_string(o.baud) + ": not a standard rate");
  const auto dir = std::filesystem::temp_directory_path() / ("spiraldnc-bench-receive-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto sent = dir / "SENT.MPF", got = dir / "GOT.MPF";
  const std::string program = bench_program_of(o.bytes);
  std::ofstream(sent, std::ios::binary) << program;
  common::ChildProcess sim(common::ChildProcess::self_binary(), {"-q", "sim", "--mode", "send", "--program",
                                                                 sent.string(), "--baud", std::to_string(o.baud)});
  const std::string line = sim.read_line(10);
  if (line.rfind("port: ", 0) != 0) throw common::RuntimeError("bench receive: the simulator printed '" + line + "'");
  dnc::ReceiveRequest request;
  request.device = line.substr(6);
  request.port = common::default_port_profile();
  request.port.baud = o.baud;
  request.output = got;
  request.limits = engine::dialect_limits_for(common::default_machine_profile());
  const BenchClock clock;
  const dnc::ReceiveResult r = dnc::receive_program(request);
  const int sim_status = sim.wait(10);
  const bool identical = common::read_file(got) == program;
  const nlohmann::ordered_json j = {{"baud", o.baud},
                                    {"bytes", r.wire_bytes},
                                    {"program_bytes", r.program_bytes},
                                    {"seconds", r.seconds},
                                    {"line_bytes_per_s", request.port.line_bytes_per_s()},
                                    {"line_fraction", r.line_fraction},
                                    {"identical", identical},
                                    {"errors", r.errors.size()},
                                    {"xoff", r.xoff_sent},
                                    {"cpu_s", clock.cpu_s()},
                                    {"sim_exit", sim_status}};
  print_bench_line(j);
  std::filesystem::remove_all(dir);
  return identical && r.errors.empty() ? common::kExitOk : common::kExitRuntime;
}

}  // namespace

void add_receive_bench(CLI::App& bench, CommandTable& table) {
  register_bench<BenchOptions>(
      bench, table, "receive", "Receive a program the control sends, at the line rate (from the simulator)",
      [](CLI::App& c, BenchOptions& o) {
        c.add_option("--bytes", o.bytes, "Program size (default 1000000)");
        c.add_option("--baud", o.baud, "Line rate (default 115200)");
      },
      run);
}

}  // namespace app
