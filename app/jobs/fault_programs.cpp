#include "app/jobs/fault_programs.h"

#include <cstdio>
#include <fstream>
#include <sstream>

#include "app/jobs/fault_sim.h"
#include "app/jobs/plan_job.h"
#include "common/child_process.h"
#include "common/machine_profile.h"
#include "engine/gcode/parser.h"
#include "engine/gcode/scan.h"
#include "common/atomic_file.h"
#include "common/error.h"
#include "common/profile_locator.h"
#include "common/profile_text.h"
#include "dnc/stream/progress_journal.h"

namespace app {
namespace {

namespace fs = std::filesystem;
using common::ChildProcess;

constexpr std::size_t kBufferBytes = 4096;
constexpr double kDataTimeoutS = 1.0;
constexpr std::size_t kRestartMarginBytes = 32;  // restart_point.h's margin for bytes in flight
constexpr std::size_t kLongestBlockBytes = 64;   // of the campaign's programs: a record follows a whole block
constexpr std::size_t kQueueBytes = 256;         // written but not yet drained at a record (the line's queue)
constexpr std::size_t kSampleLines = 420;
constexpr int kForeignMoves = 420;

fs::path write(const fs::path& path, const std::string& text) {
  common::write_file_atomically(path, text);
  return path;
}

// The bundled sample planned, cut to its first lines, ended with a retract to its own safe height.
fs::path sample_program(const fs::path& dir) {
  PlanJobArgs plan;
  plan.mesh = (common::data_dir() / "sample-part.stl").string();
  plan.scallop_mm = 0.05;
  plan.output = (dir / "sample-full.mpf").string();
  const PlanJobResult planned = run_plan_job(plan);
  std::istringstream in(common::read_file(plan.output));
  std::string text, line;
  for (std::size_t n = 0; n < kSampleLines && std::getline(in, line); ++n) text += line + "\n";
  char end[64];
  std::snprintf(end, sizeof end, "G0 Z%.3f\nM5\nM30\n", planned.machine.safe_z_mm);
  return write(dir / "SAMPLE.MPF", text + end);
}

}  // namespace

std::string foreign_finishing_program(int moves) {
  std::string p = "%_N_OTHER_MPF\n;$PATH=/_N_MPF_DIR\nG90 G17 G71 G94 G64\nT1 D1\nS12000 M3 M8\nR1=1500 R2=300\n";
  p += "G0 Z10\nG0 X0 Y0\nG1 Z0 F=R2\n";
  char line[96];
  for (int i = 0; i < moves; ++i) {
    const double x = (i % 40) * 1.25, y = (i / 40) * 0.8, z = -0.5 + 0.25 * ((i * 7) % 5) / 4.0;
    if (i % 60 == 30) {  // now and then an arc with its own G word, then back to G1
      std::snprintf(line, sizeof line, "G2 X%.3f Y%.3f Z%.3f CR=20\nG1\n", x, y, z);
    } else {
      std::snprintf(line, sizeof line, i == 0 ? "G1 X%.3f Y%.3f Z%.3f F=R1\n" : "X%.3f Y%.3f Z%.3f\n", x, y, z);
    }
    p += line;
  }
  p += "G0 Z10\nM9 M5\nM30\n";
  return p;
}

FaultBench fault_bench_setup(const fs::path& dir, int baud, double speed) {
  FaultBench b;
  b.baud = baud;
  b.speed = speed;
  b.data_timeout_s = kDataTimeoutS;
  b.record_bytes = dnc::kRecordEveryBytes + kLongestBlockBytes;
  b.overlap_bytes = kBufferBytes + kRestartMarginBytes + b.record_bytes + kQueueBytes;
  std::string machine = common::read_file(common::locate_profile(common::ProfileKind::Machine, "siemens-802d"));
  machine = common::with_toml_value(common::with_toml_value(machine, "size_bytes", std::to_string(kBufferBytes)),
                                    "data_timeout_s", std::to_string(kDataTimeoutS));
  b.machine_profile = write(dir / "machine.toml", machine);
  const std::string port =
      common::with_toml_value(common::read_file(common::locate_profile(common::ProfileKind::Port, "802d-115200")),
                              "baud", std::to_string(baud));
  b.port_profile = write(dir / "port.toml", port);
  b.parity_port_profile = write(dir / "port-even.toml", common::with_toml_value(port, "parity", "\"even\""));
  return b;
}

FaultProgram prepare_fault_program(const FaultBench& bench, const fs::path& path, const fs::path& dir) {
  FaultProgram p;
  p.path = path;
  std::ifstream in(path, std::ios::binary);
  std::string line;
  p.line_end_byte.push_back(0);
  bool x = false, y = false, z = false;
  while (std::getline(in, line)) {
    p.line_end_byte.push_back(p.line_end_byte.back() + line.size() + 1);
    const engine::ParseResult parsed = engine::parse_block(line, p.line_end_byte.size() - 1, engine::DialectLimits{});
    if (parsed.ok()) {
      x = x || parsed.block().x, y = y || parsed.block().y, z = z || parsed.block().z;
      if (!(x && y && z)) p.all_axes_from_line = p.line_end_byte.size();
    }
  }
  fs::create_directories(dir);
  const fs::path journal = dir / "reference.journal";
  fs::remove(journal);
  Sim sim = start_sim(bench, dir, 0, {}, "", false);
  ChildProcess streamer(ChildProcess::self_binary(),
                        {"stream", path.string(), "--journal", journal.string(), "--port", sim.device, "--baud",
                         std::to_string(bench.baud), "--progress", "none", "--profile", bench.machine_profile.string(),
                         "--port-profile", bench.port_profile.string()},
                        (dir / "reference.err").string());
  const int status = streamer.wait(10.0 * double(p.line_end_byte.back()) / bench.baud * 3 + 30);
  finish_sim(sim, bench.data_timeout_s * 2 + 5);
  if (status != 0)
    throw common::RuntimeError("bench faults: " + path.string() + " did not stream without a fault (exit " +
                               std::to_string(status) + ", see " + (dir / "reference.err").string() + ")");
  p.reference = read_trace_rows(sim.trace.string());
  p.journal_bytes = fs::file_size(journal);
  // The re-entry retracts to the profile's safe height or the program's own highest Z, when higher.
  const common::MachineProfile machine = common::load_machine_profile(bench.machine_profile);
  engine::ScanOptions options;
  options.limits = engine::dialect_limits_for(machine);
  const double highest = engine::scan_file_to_block(path, engine::BlockTarget::line(-1), options).highest_tip_z_mm;
  p.safe_z_mm = std::max(machine.safe_z_mm, highest);
  return p;
}

void require_program_choice(const std::string& which) {
  if (which != "all" && which != "sample" && which != "foreign")
    throw common::InputError("--programs " + which + ": all, sample or foreign");
}

std::vector<FaultProgram> fault_programs(const FaultBench& bench, const fs::path& dir, const std::string& which) {
  require_program_choice(which);
  std::vector<FaultProgram> programs;
  if (which != "foreign")
    programs.push_back(prepare_fault_program(bench, sample_program(dir), dir / "reference-sample"));
  if (which != "sample") {
    const fs::path foreign = write(dir / "OTHER.MPF", foreign_finishing_program(kForeignMoves));
    programs.push_back(prepare_fault_program(bench, foreign, dir / "reference-other"));
  }
  return programs;
}

}  // namespace app
