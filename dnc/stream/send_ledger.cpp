#include "dnc/stream/send_ledger.h"

namespace dnc {

SendLedger::SendLedger(std::uintmax_t control_buffer_bytes) : buffer_bytes_(control_buffer_bytes) {}

void SendLedger::on_written(std::size_t bytes) { written_ += bytes; }

void SendLedger::on_block_written(std::size_t line, bool resume_point) {
  last_line_written_ = line;
  ++blocks_written_;
  pending_.push_back({written_, line});
  if (resume_point) resume_point_ = line;
}

void SendLedger::set_queued(std::uintmax_t queued_bytes) {
  drained_ = written_ > queued_bytes ? written_ - queued_bytes : 0;
  move_drained_blocks();
}

void SendLedger::set_all_drained() {
  drained_ = written_;
  move_drained_blocks();
}

void SendLedger::move_drained_blocks() {
  while (!pending_.empty() && pending_.front().end_byte <= drained_) {
    last_line_drained_ = pending_.front().line;
    in_buffer_.push_back(pending_.front());
    pending_.pop_front();
  }
  // Blocks that ended a whole buffer before the drained byte have surely left the control's buffer.
  const std::uintmax_t oldest = drained_ > buffer_bytes_ ? drained_ - buffer_bytes_ : 0;
  while (!in_buffer_.empty() && in_buffer_.front().end_byte <= oldest) in_buffer_.pop_front();
}

std::size_t SendLedger::executing_line() const {
  if (!in_buffer_.empty()) return in_buffer_.front().line;
  if (last_line_drained_ == 0) return 0;
  return pending_.empty() ? last_line_drained_ : pending_.front().line;
}

double SendLedger::smoothed_rate(double dt_s) {
  const double now_rate = dt_s > 0 ? static_cast<double>(written_ - rate_mark_) / dt_s : 0;
  recent_rate_ = 0.8 * recent_rate_ + 0.2 * now_rate;
  rate_mark_ = written_;
  return recent_rate_;
}

}  // namespace dnc
