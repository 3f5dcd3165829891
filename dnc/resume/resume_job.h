#pragma once
// Resuming an interrupted job from its journal (`spiraldnc resume`):
//   1. read the journal; refuse a completed job (unless the operator says the control did not finish it),
//      and a program whose SHA-256 or size changed since
//   2. choose the restart line (restart_point.h): the operator's block, or the last resume point at or
//      before the first line that may not have executed
//   3. build the re-entry preamble (reentry_preamble.h) and check every line of it with the G-code module
//   4. stream preamble + program from the restart line as a new segment of the same journal (run_stream),
//      so the resumed job is journaled, and resumable again, like the first send
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>

#include "common/machine_profile.h"
#include "common/port_profile.h"
#include "dnc/resume/restart_point.h"
#include "dnc/stream/stream_request.h"

namespace dnc {

struct ResumeRequest {
  std::filesystem::path journal;
  std::optional<std::string> device;  // default: the journal's device
  OperatorTarget target;              // --from-block / --from-line
  // --unfinished: the journal says every byte was sent, but the control stopped before the program's end (a
  // reset or an alarm while it ran its buffer): resume as for any interrupted send. A serial line does not
  // tell the sender what the control executed, so only the operator can say this.
  bool unfinished = false;
  common::PortProfile port;  // framing and timeouts; the line settings come from the journal
  common::MachineProfile machine;
  CheckMode check = CheckMode::Strict;
  ProgressStyle progress = ProgressStyle::Auto;
  std::ostream* progress_out = nullptr;
};

struct ResumePlan {
  JournalState journal;
  RestartChoice restart;
  StreamRequest stream;  // ready for run_stream (make_checker seeded at the restart line)
};

/// Steps 1-3; throws InputError (missing/corrupt journal, completed job, changed program, bad target).
ResumePlan plan_resume(const ResumeRequest& request);

/// Steps 1-4.
StreamOutcome run_resume(const ResumeRequest& request);

}  // namespace dnc
