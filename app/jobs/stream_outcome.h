#pragma once
// How `stream`, `resume` and `run` end a send for the user: the one-line reason and the line telling how to
// resume go to stderr, and the outcome's exit status is returned.
#include <string>

#include "dnc/stream/stream_request.h"

namespace app {

/// Prints the reason and resume hint of an unfinished send; returns outcome.exit_code().
int report_stream_outcome(const dnc::StreamOutcome& outcome);

/// "auto" | "bar" | "lines" | "none" (validated by the option's IsMember check).
dnc::ProgressStyle parse_progress_style(const std::string& text);

}  // namespace app
