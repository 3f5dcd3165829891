#pragma once
// One run of the fault campaign (`spiraldnc bench faults`): a program streamed to the simulator with one
// fault injected at a seeded byte or block, then recovered exactly as a user would, and judged from what
// the controller executed (fault_verdict.h):
//
//   STEP 1 first send   sim (its own process, on a pty) <-- `spiraldnc stream` (its own process): the fault
//   STEP 2 damage       truncated-journal: the journal cut inside its last record
//   STEP 3 resume       a fresh sim standing where the tool stopped <-- `spiraldnc resume --journal`, until
//                       the journal says completed (at most 3 resumes; two-faults: the first resume is cut too)
//   STEP 4 judge        the traces against an uninterrupted run's: blocks lost, repeated outside the restart
//                       overlap, corrupted, unsafe re-entries; a streamer or resume that hangs or crashes
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/jobs/fault_kind.h"
#include "app/jobs/fault_verdict.h"

namespace app {

/// What every run shares: profile files, the line, the simulated speed.
struct FaultBench {
  std::filesystem::path machine_profile;      // the machine profile file (reload buffer, data timeout)
  std::filesystem::path port_profile;         // 8N1 at `baud`
  std::filesystem::path parity_port_profile;  // the same with even parity (the noise kind)
  int baud = 115200;
  double speed = 100;             // simulated execution K times real time
  double data_timeout_s = 1;      // the control's data timeout (real time): what a stopped streamer outlasts
  std::size_t overlap_bytes = 0;  // what a restart may cut again: reload buffer, margin, journal lag, line queue
  std::size_t record_bytes = 0;   // the most program bytes between two journal records (a lost record's worth)
};

/// A program of the campaign and its uninterrupted run.
struct FaultProgram {
  std::filesystem::path path;
  std::vector<TraceRow> reference;
  std::vector<std::size_t> line_end_byte;  // [line]: bytes up to the end of the line ([0] = 0)
  double safe_z_mm = 0;                    // the re-entry's retract height for this program
  std::uintmax_t journal_bytes = 0;        // the uninterrupted run's journal (journal-full limits below it)
  std::size_t all_axes_from_line = 1;      // the first line by which X, Y and Z have all been programmed
};

struct FaultRunResult {
  FaultKind kind = FaultKind::LineCut;
  std::uint64_t seed = 0;
  std::string program;     // file name
  std::string fault;       // what was injected ("drop-at-byte=5123", "SIGKILL after 3000 bytes", ...)
  int sends = 0;           // first send + resumes
  bool completed = false;  // the last control ran the program to M30
  bool hang = false;       // a streamer or resume did not end in time
  bool crash = false;      // a streamer or resume ended by a signal we did not send, or an unknown exit
  FaultVerdict verdict;
  std::string why;  // the first failure ("" when the run is clean)
  bool clean() const { return completed && !hang && !crash && verdict.clean(); }
  nlohmann::ordered_json to_json() const;
};

/// One run, its files in `dir` (created; kept for a failed run, the caller removes a clean one).
FaultRunResult run_fault(const FaultBench& bench, const FaultProgram& program, FaultKind kind, std::uint64_t seed,
                         const std::filesystem::path& dir);

}  // namespace app
