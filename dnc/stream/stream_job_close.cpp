// StreamJob's accounting and close-out: what has drained, the journal's progress records, and how a send
// ends (stream_job.h). Split from stream_job.cpp, which holds the event loop itself.
#include <spdlog/spdlog.h>

#include <cmath>

#include "dnc/stream/stream_job.h"

namespace dnc {
namespace {

double seconds_between(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

}  // namespace

void StreamJob::update_drained(Clock::time_point now) {
  const double queued = std::max(pacer_.modelled_in_flight(now), static_cast<double>(line_.output_queue_bytes()));
  const auto queued_bytes = static_cast<std::uintmax_t>(std::ceil(queued));
  drained_bytes_ = written_bytes_ > queued_bytes ? written_bytes_ - queued_bytes : 0;
  update_drained_blocks();
}

void StreamJob::update_drained_blocks() {
  while (!pending_.empty() && pending_.front().end_byte <= drained_bytes_) {
    last_line_drained_ = pending_.front().line;
    in_buffer_.push_back(pending_.front());
    pending_.pop_front();
  }
  // Blocks that ended a whole buffer before the drained byte have surely left the control's buffer.
  const std::uintmax_t buffer = request_.machine.buffer_size_bytes;
  const std::uintmax_t oldest = drained_bytes_ > buffer ? drained_bytes_ - buffer : 0;
  while (!in_buffer_.empty() && in_buffer_.front().end_byte <= oldest) in_buffer_.pop_front();
}

// The block holding the byte a full buffer behind the drained one: the control cannot be earlier.
std::size_t StreamJob::executing_line() const {
  if (!in_buffer_.empty()) return in_buffer_.front().line;
  if (last_line_drained_ == 0) return 0;
  return pending_.empty() ? last_line_drained_ : pending_.front().line;
}

void StreamJob::journal_progress(bool durable) {
  ProgressRecord p;
  p.segment = segment_;
  p.written_bytes = written_bytes_;
  p.written_block = last_line_written_;
  p.drained_bytes = drained_bytes_;
  p.drained_block = last_line_drained_;
  p.resume_point = resume_point_;
  p.elapsed_s = written_bytes_ ? seconds_between(first_write_, Clock::now()) : 0;
  journal_.append(encode(p), durable);
  if (durable) last_journal_ = Clock::now();
  journal_mark_ = drained_bytes_ + written_bytes_;
}

void StreamJob::drain_then_finish(StreamStatus status, const std::string& reason) {
  const auto now = Clock::now();
  update_drained(now);
  const bool timed_out = seconds_between(write_started_, now) >= request_.port.write_timeout_s;
  if (drained_bytes_ == written_bytes_ || timed_out || !flow_.may_send()) {
    finish(status, reason);
    return;
  }
  timer_armed_ = true;
  pace_timer_.expires_at(std::max(pacer_.drained_at(), now + std::chrono::milliseconds(1)));
  pace_timer_.async_wait([this, self = shared_from_this(), status, reason](const boost::system::error_code& ec) {
    timer_armed_ = false;
    if (!ec && !finished_) drain_then_finish(status, reason);
  });
}

void StreamJob::finish(StreamStatus status, const std::string& reason) {
  if (finished_) return;
  finished_ = true;
  const auto now = Clock::now();
  update_drained(now);
  // A dead line or a control that refuses data: drop what is still queued. An interrupt at a block
  // boundary has drained first (drain_then_finish), so the control holds whole blocks only.
  if (status != StreamStatus::Completed && status != StreamStatus::Interrupted) line_.discard_output();
  outcome_.status = status;
  outcome_.reason = reason;
  outcome_.wire_bytes = written_bytes_;
  outcome_.last_line_written = last_line_written_;
  outcome_.blocks_written = blocks_written_;
  outcome_.seconds = written_bytes_ ? seconds_between(first_write_, now) : 0;
  outcome_.held_s = held_s_;
  spdlog::debug("wire idle {:.3f} s in {} late writes (> 1 ms)", idle_s_, late_writes_);
  outcome_.xoff_count = flow_.xoff_count();
  const double active_s = std::chrono::duration<double>(pacer_.drained_at() - first_write_).count() - held_s_;
  outcome_.bytes_per_s = active_s > 0 ? double(written_bytes_) / active_s : 0;
  outcome_.line_efficiency = outcome_.bytes_per_s / request_.port.line_bytes_per_s();
  try {
    journal_progress(false);
    EndRecord end;
    end.segment = segment_;
    end.completed = status == StreamStatus::Completed;
    end.reason = reason;
    end.written_bytes = written_bytes_;
    end.written_block = last_line_written_;
    journal_.append(encode(end), true);
    journal_.sync();  // the end record is on disk before the job reports its ending
  } catch (const std::exception& e) {
    outcome_.reason += "; journal: " + std::string(e.what());
  }
  boost::system::error_code ignored;
  port_.cancel(ignored);
  pace_timer_.cancel();
  tick_timer_.cancel();
  signals_.cancel(ignored);
  if (done_) boost::asio::post(port_.get_executor(), [self = shared_from_this()] { self->done_(self->outcome_); });
}
}  // namespace dnc
