#pragma once
// The dry run's verdict and its summary: one screen for the machinist (stdout) and DIR/dryrun.json.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "dnc/flow/buffer_model.h"

#include "app/jobs/plan_job.h"
#include "dnc/stream/stream_request.h"
#include "engine/verify/verify_run.h"

namespace app {

/// One send to one simulator process: its files, how the send ended, what the simulator reported at exit.
struct SendRecord {
  std::filesystem::path trace, report;
  dnc::StreamOutcome outcome;
  nlohmann::json state;
};

/// A send that ended before the program did (the dry run resumed after it).
struct SendInterruption {
  std::size_t send = 0;        // 1-based
  std::string status, reason;  // dnc::to_string(outcome.status), outcome.reason
  std::size_t last_line_written = 0;
};

/// The sends of one job added up (a resumed job has several).
struct StreamTotals {
  std::size_t sends = 0;
  double seconds = 0, held_s = 0, line_efficiency = 0;  // efficiency: wire bytes / (line rate x unheld time)
  std::uintmax_t wire_bytes = 0;
  std::size_t xoff_holds = 0, bytes_after_xoff_max = 0, overflows = 0, starvations = 0;
  double starvation_dwell_s = 0;     // as the simulator saw them, in its (speeded-up) time
  double simulated_machining_s = 0;  // the simulator's, first move to program end, every send
  dnc::MachineStarvation machine;    // the same program at the real line rate (dnc/flow/buffer_model.h)
  std::vector<std::string> alarms;   // "number text (block N)" of every simulator
  std::vector<SendInterruption> interruptions;
};

/// Adds up the sends; alarms raised by faults the user asked for are listed too.
StreamTotals stream_totals(const std::vector<SendRecord>& sends, const common::PortProfile& port);

/// The program's starvation in the machine's time at the port's line rate, into the control's buffer.
dnc::MachineStarvation machine_starvation(const std::filesystem::path& program, const common::MachineProfile& machine,
                                          const common::PortProfile& port);

/// `speed` is the simulator's time factor (the simulator's own starvation count is in its time, shown beside
/// the machine's).
/// Prints the summary, writes <out_dir>/dryrun.json (atomically) and returns 1 when a critical check fails (a
/// gouge beyond the tolerance plus the words' rounding, a rapid through material, a buffer overflow), else 0;
/// under-cut beyond the allowance and incomplete coverage are warnings (WARN lines, "passed" stays true).
int print_dryrun_summary(const std::filesystem::path& out_dir, const std::string& mesh, const PlanJobResult& plan,
                         const common::PortProfile& port, const StreamTotals& totals, const engine::VerifyResult& v,
                         double speed);

}  // namespace app
