#pragma once
// The streaming job as a library call, shared by `stream`, `resume`, `run` and `dryrun`:
//   StreamOutcome outcome = run_stream(request);
// It opens the port (exclusive), journals the send, streams with XON/XOFF and pacing, and returns how it ended.
// Every ending other than Completed leaves the journal on disk and outcome.resume_hint says how to resume.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "common/machine_profile.h"
#include "common/port_profile.h"
#include "dnc/flow/pacer.h"
#include "dnc/stream/block_checker.h"

namespace dnc {

enum class ProgressStyle { Auto, Bar, Lines, None };

/// The figures of a send so far, for a caller that keeps its own record (the shop service).
struct StreamProgress {
  std::size_t blocks_written = 0;
  std::uintmax_t wire_bytes = 0;
  std::uintmax_t total_wire_bytes = 0;
  std::size_t xoff_count = 0;
  bool held = false;  // the control holds the line (XOFF) now
  /// The earliest program line the control may be executing: the one holding the byte a full reload
  /// buffer behind what has drained (the rule resume restarts by); 0 before any block has drained.
  std::size_t executing_line = 0;
};

/// Where a resumed send starts and what it sends first (from dnc/resume).
struct ResumeStart {
  std::size_t restart_line = 1;       // first program line sent verbatim
  std::uintmax_t restart_offset = 0;  // its byte offset in the program
  std::vector<std::string> preamble;  // re-entry lines sent before it
};

struct StreamRequest {
  std::filesystem::path program;
  std::string device;
  common::PortProfile port;
  common::MachineProfile machine;
  std::filesystem::path journal;  // empty: "<program>.journal"
  CheckMode check = CheckMode::Strict;
  /// Makes the checker for this send (a resume seeds it with the state at the restart line); empty: the
  /// G-code module's checker from the power-on state (make_gcode_checker).
  std::function<std::unique_ptr<BlockChecker>()> make_checker;
  std::optional<ResumeStart> resume;  // set: append a segment to an existing journal
  ProgressStyle progress = ProgressStyle::Auto;
  std::ostream* progress_out = nullptr;  // nullptr: stderr
  /// Asked every tick (100 ms): true stops the send at the next block boundary, as SIGINT does.
  std::function<bool()> stop_requested;
  /// SIGINT and SIGTERM stop the send at the next block boundary (a service with many sends handles them itself).
  bool stop_on_signals = true;
  /// Told every tick how far the send is.
  std::function<void(const StreamProgress&)> on_progress;
  std::size_t max_in_flight_bytes = 0;  // pacing; 0: pacer_settings_for(line rate) (see flow/pacer.h)
  std::size_t chunk_bytes = 0;
};

enum class StreamStatus { Completed, Rejected, LineLost, XoffTimeout, StartTimeout, Interrupted, WriteError };

struct StreamOutcome {
  StreamStatus status = StreamStatus::Completed;
  std::string reason;  // one line
  std::filesystem::path journal;
  std::string resume_hint;        // "resume with: spiraldnc resume --journal J" (empty when completed)
  std::uintmax_t wire_bytes = 0;  // written in this send
  std::size_t last_line_written = 0;
  std::size_t blocks_written = 0;
  double seconds = 0;          // from the first byte to the end
  double bytes_per_s = 0;      // wire bytes / seconds while not held
  double line_efficiency = 0;  // bytes_per_s / line rate
  double held_s = 0;           // total time held by XOFF
  std::size_t xoff_count = 0;
  double cpu_s = 0;  // user + system CPU of this process during the send
  /// 0 when Completed, 1 (runtime) otherwise; Rejected blocks are input errors: 2.
  int exit_code() const;
};

/// Runs one send to the end. Throws InputError/RuntimeError only before anything is sent (bad program,
/// busy or missing port, unfinished journal in the way); every later failure is an outcome.
StreamOutcome run_stream(const StreamRequest& request);

/// The journal path used when none is given: "<program>.journal".
std::filesystem::path default_journal_path(const std::filesystem::path& program);

const char* to_string(StreamStatus status);

}  // namespace dnc
