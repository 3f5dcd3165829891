// StreamJob's accounting and close-out: what has drained (into its SendLedger) and how a send ends: the
// outcome, the journal's end record, the handlers cancelled (stream_job.h). stream_job.cpp holds the handlers.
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
  const double queued = std::max(pacer_.modelled_in_flight(now), static_cast<double>(line().output_queue_bytes()));
  ledger_.set_queued(static_cast<std::uintmax_t>(std::ceil(queued)));
}

double StreamJob::elapsed_s(Clock::time_point now) const {
  return ledger_.written_bytes() ? seconds_between(write_.first, now) : 0;
}

void StreamJob::drain_then_finish(StreamStatus status, const std::string& reason) {
  const auto now = Clock::now();
  update_drained(now);
  const bool timed_out = seconds_between(write_.started, now) >= request().port.write_timeout_s;
  if (ledger_.all_drained() || timed_out || !flow_.may_send()) {
    finish(status, reason);
    return;
  }
  write_.timer_armed = true;
  pace_timer_.expires_at(std::max(pacer_.drained_at(), now + std::chrono::milliseconds(1)));
  pace_timer_.async_wait([this, self = shared_from_this(), status, reason](const boost::system::error_code& ec) {
    write_.timer_armed = false;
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
  if (status != StreamStatus::Completed && status != StreamStatus::Interrupted) line().discard_output();
  outcome_.status = status;
  outcome_.reason = reason;
  outcome_.wire_bytes = ledger_.written_bytes();
  outcome_.last_line_written = ledger_.last_line_written();
  outcome_.blocks_written = ledger_.blocks_written();
  outcome_.seconds = elapsed_s(now);
  outcome_.held_s = holds_.held_s();
  spdlog::debug("wire idle {:.3f} s in {} late writes (> 1 ms)", write_.idle_s, write_.late);
  outcome_.xoff_count = flow_.xoff_count();
  const double active_s = std::chrono::duration<double>(pacer_.drained_at() - write_.first).count() - holds_.held_s();
  outcome_.bytes_per_s = active_s > 0 ? double(ledger_.written_bytes()) / active_s : 0;
  outcome_.line_efficiency = outcome_.bytes_per_s / request().port.line_bytes_per_s();
  try {
    journal_.close(ledger_, elapsed_s(now), status == StreamStatus::Completed, reason);
  } catch (const std::exception& e) {
    // The journal could not record how the send ended: not a completed job, whatever went down the line.
    if (outcome_.status == StreamStatus::Completed) outcome_.status = StreamStatus::WriteError;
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
