#pragma once
// WirePacer: a pty moves bytes instantly, a serial line does not. The pacer hands out credit for
// baud / bits-per-character bytes per second of real time, so the simulator takes bytes off the master no
// faster than the line could carry them. Credit does not pile up while the line is idle beyond a small
// burst (one UART FIFO's worth, or one tick's worth at high rates), as a real line cannot catch up either;
// and it lapses as soon as the line is found empty, so only bytes that were waiting ever use it.
#include <cstddef>

namespace simulator {

class WirePacer {
 public:
  /// `bytes_per_s` > 0; `burst_bytes` caps unused credit (at least 1).
  WirePacer(double bytes_per_s, double burst_bytes);

  /// Adds credit for the real time elapsed up to `now_s` (monotonic seconds).
  void advance_to(double now_s);
  /// Whole bytes that may be taken now.
  std::size_t available() const;
  /// Seconds before the last advance_to() at which byte `k` (1-based) of the next take would have
  /// finished arriving: credit accrued during a stall of ours belongs to bytes that were already on the line.
  double lateness_s(std::size_t k) const;
  /// Uses credit for `bytes` taken (at most available()).
  void consume(std::size_t bytes);
  /// Drops all credit (the line was stopped: bytes held by the sender's flow control do not accrue).
  void reset_credit() { credit_bytes_ = 0; }
  /// The line was found empty: credit for whole bytes lapses (nothing was waiting to use it), so later
  /// bytes are not dated back into the idle time; the fraction of a byte in transit is kept.
  void line_idle();
  /// Seconds until `bytes` of credit will be available (0 when already there).
  double seconds_until(std::size_t bytes) const;

  double bytes_per_s() const { return bytes_per_s_; }

 private:
  double bytes_per_s_;
  double burst_bytes_;
  double credit_bytes_ = 0;
  double last_s_ = -1;
};

}  // namespace simulator
