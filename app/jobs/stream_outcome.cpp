#include "app/jobs/stream_outcome.h"

#include <iostream>

namespace app {

int report_stream_outcome(const dnc::StreamOutcome& outcome) {
  if (outcome.status != dnc::StreamStatus::Completed) {
    std::cerr << "spiraldnc: " << outcome.reason << "\n";
    if (!outcome.resume_hint.empty()) std::cerr << outcome.resume_hint << "\n";
  }
  return outcome.exit_code();
}

dnc::ProgressStyle parse_progress_style(const std::string& text) {
  if (text == "bar") return dnc::ProgressStyle::Bar;
  if (text == "lines") return dnc::ProgressStyle::Lines;
  if (text == "none") return dnc::ProgressStyle::None;
  return dnc::ProgressStyle::Auto;
}

}  // namespace app
