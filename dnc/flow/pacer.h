#pragma once
// Pacer: paces writes to the line rate so that little is ever in flight (pure, no I/O).
// A pty buffers kilobytes and a USB adapter's FIFO does too: a byte handed to the kernel is as good as sent,
// yet it reaches the controller only at baud / bits-per-char. If the streamer wrote ahead, the controller's
// XOFF would be followed by everything still queued. So the pacer models the wire:
//
//   line_free_at_ = max(line_free_at_, now) + n / rate      after each write of n bytes
//   in_flight(now) = max(modelled bytes not yet on the wire, bytes the driver reports queued (TIOCOUTQ))
//   a write of up to chunk bytes may start when in_flight(now) + n <= max_in_flight
//
// Bytes received by the controller after it sent XOFF are then at most max_in_flight (queued when XOFF left)
// plus nothing more, since the streamer stops before the next write (one write in flight at a time).
// Known limit: the model trusts the line rate; a wire slower than baud/bits (a USB adapter set wrong) is
// caught only where the driver reports its queue (TIOCOUTQ).
#include <chrono>
#include <cstddef>

namespace dnc {

struct PacerSettings {
  double line_bytes_per_s = 1920;  // baud / bits per char
  std::size_t max_in_flight = 24;  // bytes written but not yet on the wire, at most
  std::size_t chunk_bytes = 8;     // largest single write
};

/// Settings for a line rate that keep bytes-after-XOFF within `after_xoff_budget` (32): the controller sees
/// what is in flight when it sends XOFF plus what the streamer writes until it has read the XOFF, so
///   max_in_flight = min(24, budget - rate x reaction_s)     (reaction_s = 1.5 ms: wake-up + one chunk)
///   chunk_bytes   = max(2, max_in_flight / 3)               (room for two late wake-ups before the wire idles)
/// e.g. 115200 8N1: 14 in flight, chunks of 4; 38400 and below: 24 and 8.
PacerSettings pacer_settings_for(double line_bytes_per_s, std::size_t after_xoff_budget = 32);

class Pacer {
 public:
  using Clock = std::chrono::steady_clock;

  explicit Pacer(PacerSettings settings);

  /// Bytes that may be written at `now` (0..chunk_bytes); driver_queued_bytes: TIOCOUTQ, 0 when unknown.
  std::size_t allowance(Clock::time_point now, std::size_t driver_queued_bytes = 0) const;
  /// Earliest time a write of `bytes` (<= chunk_bytes) fits, ignoring the driver's report.
  Clock::time_point next_fit(std::size_t bytes, Clock::time_point now) const;
  /// Records a completed write of `bytes` handed to the kernel at `now`.
  void on_written(std::size_t bytes, Clock::time_point now);
  /// Modelled bytes still queued ahead of the wire at `now`.
  double modelled_in_flight(Clock::time_point now) const;
  /// When the modelled wire has sent everything written so far.
  Clock::time_point drained_at() const { return line_free_at_; }
  const PacerSettings& settings() const { return settings_; }

 private:
  PacerSettings settings_;
  Clock::time_point line_free_at_{};
};

}  // namespace dnc
