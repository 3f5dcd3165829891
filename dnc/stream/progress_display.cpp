#include "dnc/stream/progress_display.h"

#include <cmath>
#include <cstdio>
#include <ostream>

namespace dnc {

std::string state_text(FlowState state, double state_s) {
  if (state == FlowState::Held) return "held by XOFF for " + std::to_string(static_cast<long>(state_s)) + " s";
  return to_string(state);
}

std::string clock_text(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "--:--";
  const long s = std::lround(seconds);
  char text[32];
  std::snprintf(text, sizeof text, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  return text;
}

void ProgressDisplay::update(const ProgressSnapshot& s, std::chrono::steady_clock::time_point now) {
  if (style_ == Style::None) return;
  const double fraction = s.total_bytes ? std::min(1.0, double(s.sent_bytes) / double(s.total_bytes)) : 0.0;
  const double eta =
      s.bytes_per_s > 0 ? double(s.total_bytes - std::min(s.total_bytes, s.sent_bytes)) / s.bytes_per_s : -1;
  char head[160];
  std::snprintf(head, sizeof head, "%5.1f%%  block %zu  %.0f B/s  ETA %s  ", 100.0 * fraction, s.line, s.bytes_per_s,
                clock_text(eta).c_str());
  const std::string status = state_text(s.state, s.state_s);
  if (style_ == Style::Bar) {
    constexpr std::size_t kWidth = 24;
    const auto filled = static_cast<std::size_t>(fraction * kWidth);
    std::string bar(kWidth + 3, '.');
    bar.front() = '[';
    bar[kWidth + 1] = ']';
    bar.back() = ' ';
    for (std::size_t i = 0; i < filled; ++i) bar[i + 1] = '#';
    out_ << "\r" << bar << head << status << "\x1b[K" << std::flush;
    drew_ = true;
    return;
  }
  if (now - last_line_ < std::chrono::seconds(5) && s.state == last_state_) return;
  last_line_ = now;
  last_state_ = s.state;
  out_ << "progress: " << head << status << "\n" << std::flush;
}

void ProgressDisplay::finish(const std::string& summary) {
  if (style_ == Style::None) return;
  if (drew_) out_ << "\n";
  out_ << summary << "\n" << std::flush;
}

}  // namespace dnc
