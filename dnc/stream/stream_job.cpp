#include "dnc/stream/stream_job.h"

#include <spdlog/spdlog.h>

#include <csignal>

#include "common/error.h"

namespace dnc {
namespace {

constexpr auto kTick = std::chrono::milliseconds(100);

PacerSettings pacing(const StreamRequest& request) {
  PacerSettings s = pacer_settings_for(request.port.line_bytes_per_s());
  if (request.max_in_flight_bytes) s.max_in_flight = request.max_in_flight_bytes;
  if (request.chunk_bytes) s.chunk_bytes = request.chunk_bytes;
  return s;
}

double seconds_between(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

}  // namespace

StreamJob::StreamJob(std::unique_ptr<StreamParts> parts, const boost::asio::any_io_executor& executor)
    : parts_(std::move(parts)), line_(*parts_->line), feed_(*parts_->feed), journal_(*parts_->journal),
      segment_(parts_->segment), request_(parts_->request), display_(*parts_->display),
      total_wire_bytes_(parts_->total_wire_bytes), port_(executor, line_.fd()), pace_timer_(executor),
      tick_timer_(executor), signals_(executor),
      flow_(request_.port.xon_char, request_.port.xoff_char,
            request_.port.start_with_xon && request_.port.handshake == common::Handshake::XonXoff, Clock::now()),
      pacer_(pacing(request_)) {}

StreamJob::~StreamJob() {
  // LibSerial owns the descriptor: hand it back instead of closing it.
  boost::system::error_code ignored;
  port_.cancel(ignored);
  port_.release();
}

void StreamJob::start(Done done) {
  done_ = std::move(done);
  last_tick_ = Clock::now();
  boost::system::error_code ec;
  port_.non_blocking(true, ec);  // reads take what is waiting and never block the loop
  if (ec) {
    finish(StreamStatus::LineLost, "line lost (" + ec.message() + ")");
    return;
  }
  if (request_.stop_on_signals) {
    signals_.add(SIGINT);
    signals_.add(SIGTERM);
    signals_.async_wait([this, self = shared_from_this()](const boost::system::error_code& e, int n) {
      if (!e) on_signal(n);
    });
  }
  wait_readable();
  arm_tick();
  do_write();
}

void StreamJob::wait_readable() {
  port_.async_wait(boost::asio::posix::descriptor_base::wait_read,
                   [this, self = shared_from_this()](const boost::system::error_code& ec) {
                     if (finished_ || ec == boost::asio::error::operation_aborted) return;
                     if (ec) {
                       finish(StreamStatus::LineLost, "line lost while waiting to read (" + ec.message() + ")");
                       return;
                     }
                     if (read_waiting()) wait_readable();
                   });
  // The reactor reports a byte's arrival once (edge-triggered) and only to a wait already registered: a
  // byte that came after the last read but before this wait would sit unread until the next one. So read
  // once more, now that the wait is in place.
  read_waiting();
}

bool StreamJob::read_waiting() {
  for (;;) {
    boost::system::error_code ec;
    const std::size_t n = port_.read_some(boost::asio::buffer(rx_), ec);
    if (ec == boost::asio::error::would_block || ec == boost::asio::error::try_again) return true;
    if (ec) {
      // A control that ends the program (M30 / end of transmission) may close the line at once: if every
      // byte was written and has drained, the job is complete, not lost.
      // The pacer's model may still count the last few bytes in flight when a fast control has them
      // already; a close within that window after everything was written is the control's doing.
      if (all_written_) {
        update_drained(Clock::now());
        if (written_bytes_ - drained_bytes_ <= pacer_.settings().max_in_flight) {
          drained_bytes_ = written_bytes_;
          update_drained_blocks();
          finish(StreamStatus::Completed, "completed (the control closed the line after the end of the program)");
          return false;
        }
      }
      finish(StreamStatus::LineLost, "line lost while reading (" + ec.message() + ")");
      return false;
    }
    on_received(n);
    if (finished_) return false;
  }
}

void StreamJob::on_received(std::size_t n) {
  n = line_.filter_input(rx_.data(), n);  // a Telnet line's commands are not the control's bytes
  const bool could_send = flow_.may_send();
  flow_.on_received(std::string_view(rx_.data(), n), Clock::now());
  if (!could_send && flow_.may_send()) {
    spdlog::debug("XON: released");
    warned_hold_ = false;
    do_write();
  }
  if (stop_requested_ && !flow_.may_send() && !writing_) {
    finish(StreamStatus::Interrupted, "interrupted by signal while the control held the line");
  }
}

void StreamJob::do_write() {
  if (finished_ || writing_ || timer_armed_ || all_written_ || !flow_.may_send()) return;
  // What the control sent while we were away (a stall, a busy machine) counts before the next byte goes.
  if (!read_waiting() || finished_ || writing_ || timer_armed_ || all_written_ || !flow_.may_send()) return;
  if (!piece_ || piece_pos_ == piece_->bytes.size()) {
    if (stop_requested_) {
      drain_then_finish(StreamStatus::Interrupted, stop_reason_ == "cancelled"
                                                       ? "cancelled at a block boundary"
                                                       : "interrupted by signal at a block boundary");
      return;
    }
    try {
      piece_ = feed_.next();
    } catch (const std::exception& e) {
      finish(StreamStatus::Rejected, e.what());
      return;
    }
    piece_pos_ = 0;
    if (!piece_) {
      all_written_ = true;  // complete once everything has drained (checked then, and by the tick)
      timer_armed_ = true;
      pace_timer_.expires_at(pacer_.drained_at() + std::chrono::milliseconds(1));
      pace_timer_.async_wait([this, self = shared_from_this()](const boost::system::error_code& ec) {
        timer_armed_ = false;
        if (ec || finished_) return;
        update_drained(Clock::now());
        if (drained_bytes_ == written_bytes_) finish(StreamStatus::Completed, "completed");
      });
      return;
    }
    if (piece_->check_error) {
      if (request_.check == CheckMode::Strict) {
        finish(StreamStatus::Rejected, request_.program.string() + ":" + *piece_->check_error + " (not sent)");
        return;
      }
      spdlog::warn("{}:{} (sent anyway: --check warn)", request_.program.string(), *piece_->check_error);
    }
  }
  const auto now = Clock::now();
  const std::size_t remaining = piece_->bytes.size() - piece_pos_;
  const std::size_t room = pacer_.allowance(now, line_.output_queue_bytes());
  if (room == 0) {
    timer_armed_ = true;
    pace_timer_.expires_at(pacer_.next_fit(std::min(remaining, pacer_.settings().chunk_bytes), now));
    pace_timer_.async_wait([this, self = shared_from_this()](const boost::system::error_code& ec) {
      timer_armed_ = false;
      if (!ec) do_write();
    });
    return;
  }
  const std::size_t n = std::min(room, remaining);
  writing_ = true;
  write_started_ = now;
  if (written_bytes_ == 0) first_write_ = now;
  boost::asio::async_write(port_, boost::asio::buffer(piece_->bytes.data() + piece_pos_, n),
                           [this, self = shared_from_this()](const boost::system::error_code& ec,
                                                             std::size_t written) {
                             writing_ = false;
                             if (finished_) return;
                             if (ec) {
                               const bool gone = ec == boost::asio::error::eof || ec.value() == EIO ||
                                                 ec.value() == ENXIO || ec.value() == EPIPE;
                               finish(gone ? StreamStatus::LineLost : StreamStatus::WriteError,
                                      std::string(gone ? "line lost" : "write error") + " (" + ec.message() + ")");
                               return;
                             }
                             on_written(written);
                             do_write();
                           });
}

void StreamJob::on_written(std::size_t bytes) {
  const auto now = Clock::now();
  if (written_bytes_ > 0 && now > pacer_.drained_at()) {
    const double gap = seconds_between(pacer_.drained_at(), now);
    idle_s_ += gap;
    if (gap > 0.001) ++late_writes_;
  }
  pacer_.on_written(bytes, now);
  written_bytes_ += bytes;
  piece_pos_ += bytes;
  if (piece_pos_ == piece_->bytes.size()) on_piece_written();
}

void StreamJob::on_piece_written() {
  if (piece_->kind != WirePiece::Kind::Program) return;
  last_line_written_ = piece_->line;
  ++blocks_written_;
  pending_.push_back({written_bytes_, piece_->line});
  if (piece_->resume_point) {
    resume_point_ = piece_->line;
    update_drained(Clock::now());
    journal_progress(true);  // durable at every resume point
  }
}

void StreamJob::arm_tick() {
  tick_timer_.expires_after(kTick);
  tick_timer_.async_wait([this, self = shared_from_this()](const boost::system::error_code& ec) {
    if (!ec && !finished_) on_tick();
  });
}

void StreamJob::on_tick() {
  const auto now = Clock::now();
  const double dt = seconds_between(last_tick_, now);
  last_tick_ = now;
  update_drained(now);
  const auto& port = request_.port;
  const double in_state = flow_.seconds_in_state(now);
  if (flow_.state() == FlowState::Held) {
    held_s_ += dt;
    const double abort_s = port.xoff_abort_s > 0 ? port.xoff_abort_s : port.xoff_warn_s;
    if (port.xoff_timeout_action == common::XoffTimeoutAction::Abort && in_state >= abort_s) {
      finish(StreamStatus::XoffTimeout, "held by XOFF for " + std::to_string(long(in_state)) + " s: aborted");
      return;
    }
    if (!warned_hold_ && in_state >= port.xoff_warn_s) {
      warned_hold_ = true;
      spdlog::warn("held by XOFF for {:.0f} s (feed hold or a control alarm?): still waiting", in_state);
    }
  } else if (flow_.state() == FlowState::WaitingForXon && in_state >= port.start_timeout_s) {
    finish(StreamStatus::StartTimeout, "no XON from the control within " + std::to_string(long(in_state)) + " s");
    return;
  }
  if (writing_ && seconds_between(write_started_, now) >= port.write_timeout_s) {
    finish(StreamStatus::LineLost, "a write made no progress for " + std::to_string(long(port.write_timeout_s)) + " s");
    return;
  }
  // At least once a second: a progress record, fsynced (only when something moved since the last one).
  if (now - last_journal_ >= std::chrono::seconds(1) && drained_bytes_ + written_bytes_ != journal_mark_) {
    journal_progress(true);
  }
  recent_rate_ = 0.8 * recent_rate_ + 0.2 * (dt > 0 ? double(written_bytes_ - rate_bytes_mark_) / dt : 0);
  rate_bytes_mark_ = written_bytes_;
  display_.update({written_bytes_, total_wire_bytes_, last_line_written_, recent_rate_, flow_.state(), in_state}, now);
  if (request_.on_progress) {
    request_.on_progress({blocks_written_, written_bytes_, total_wire_bytes_, flow_.xoff_count(),
                          flow_.state() == FlowState::Held, executing_line()});
  }
  if (request_.stop_requested && !stop_requested_ && request_.stop_requested()) {
    request_stop("cancelled");
    if (finished_) return;
  }
  if (all_written_ && drained_bytes_ == written_bytes_) {
    finish(StreamStatus::Completed, "completed");
    return;
  }
  arm_tick();
}

void StreamJob::on_signal(int signal_number) {
  signals_.async_wait([this, self = shared_from_this()](const boost::system::error_code& ec, int n) {
    if (!ec) on_signal(n);
  });
  request_stop(signal_number == SIGINT ? "SIGINT" : "SIGTERM");
}

// Stops at the next block boundary (at once when held, or when asked a second time).
void StreamJob::request_stop(const std::string& by) {
  spdlog::warn("{}: stopping at the next block boundary", by);
  if (stop_requested_ || !flow_.may_send() || all_written_) {
    finish(StreamStatus::Interrupted, (by == "cancelled" ? std::string("cancelled") : "interrupted by " + by));
    return;
  }
  stop_requested_ = true;
  stop_reason_ = by;
  if (!writing_ && (!piece_ || piece_pos_ == piece_->bytes.size())) {
    pace_timer_.cancel();
    timer_armed_ = false;
    do_write();
  }
}

}  // namespace dnc
