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

XonXoff flow_of(const common::PortProfile& port) {
  return XonXoff(port.xon_char, port.xoff_char, port.start_with_xon && port.handshake == common::Handshake::XonXoff,
                 std::chrono::steady_clock::now());
}

}  // namespace

StreamJob::StreamJob(std::unique_ptr<StreamParts> parts, const boost::asio::any_io_executor& executor)
    : parts_(std::move(parts)),
      port_(executor, parts_->line->fd()),
      pace_timer_(executor),
      tick_timer_(executor),
      signals_(executor),
      flow_(flow_of(parts_->request.port)),
      pacer_(pacing(parts_->request)),
      ledger_(parts_->request.machine.buffer_size_bytes),
      holds_(parts_->request.port),
      journal_(*parts_->journal, parts_->segment) {}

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
  if (request().stop_on_signals) {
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
      if (write_.all_written) {
        update_drained(Clock::now());
        if (ledger_.written_bytes() - ledger_.drained_bytes() <= pacer_.settings().max_in_flight) {
          ledger_.set_all_drained();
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
  n = line().filter_input(rx_.data(), n);  // a Telnet line's commands are not the control's bytes
  const bool could_send = flow_.may_send();
  flow_.on_received(std::string_view(rx_.data(), n), Clock::now());
  if (!could_send && flow_.may_send()) {
    spdlog::debug("XON: released");
    holds_.on_released();
    do_write();
  }
  if (!stop_reason_.empty() && !flow_.may_send() && !write_.in_flight) {
    finish(StreamStatus::Interrupted, "interrupted by signal while the control held the line");
  }
}

void StreamJob::do_write() {
  const auto blocked = [this] {
    return finished_ || write_.in_flight || write_.timer_armed || write_.all_written || !flow_.may_send();
  };
  if (blocked()) return;
  // What the control sent while we were away (a stall, a busy machine) counts before the next byte goes.
  if (!read_waiting() || blocked()) return;
  if (write_.piece_done() && !next_piece()) return;
  const auto now = Clock::now();
  const std::size_t remaining = write_.piece->bytes.size() - write_.piece_pos;
  const std::size_t room = pacer_.allowance(now, line().output_queue_bytes());
  if (room == 0) {
    write_.timer_armed = true;
    pace_timer_.expires_at(pacer_.next_fit(std::min(remaining, pacer_.settings().chunk_bytes), now));
    pace_timer_.async_wait([this, self = shared_from_this()](const boost::system::error_code& ec) {
      write_.timer_armed = false;
      if (!ec) do_write();
    });
    return;
  }
  const std::size_t n = std::min(room, remaining);
  write_.in_flight = true;
  write_.started = now;
  if (ledger_.written_bytes() == 0) write_.first = now;
  boost::asio::async_write(port_, boost::asio::buffer(write_.piece->bytes.data() + write_.piece_pos, n),
                           [this, self = shared_from_this()](const boost::system::error_code& ec, std::size_t written) {
                             write_.in_flight = false;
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

bool StreamJob::next_piece() {
  if (!stop_reason_.empty()) {
    drain_then_finish(StreamStatus::Interrupted, stop_reason_ == "cancelled"
                                                     ? "cancelled at a block boundary"
                                                     : "interrupted by signal at a block boundary");
    return false;
  }
  if (!journal_.has_room()) {
    // A stop at a block boundary as an interrupt's: the line is sound, so what is queued still goes out.
    drain_then_finish(StreamStatus::Interrupted, parts_->journal_path.string() +
                                                     ": no disk left to journal the next block (a full disk or a file "
                                                     "size limit): stopped at a block boundary");
    return false;
  }
  try {
    write_.piece = parts_->feed->next();
  } catch (const std::exception& e) {
    finish(StreamStatus::Rejected, e.what());
    return false;
  }
  write_.piece_pos = 0;
  if (!write_.piece) {
    write_.all_written = true;  // complete once everything has drained (checked then, and by the tick)
    write_.timer_armed = true;
    pace_timer_.expires_at(pacer_.drained_at() + std::chrono::milliseconds(1));
    pace_timer_.async_wait([this, self = shared_from_this()](const boost::system::error_code& ec) {
      write_.timer_armed = false;
      if (ec || finished_) return;
      update_drained(Clock::now());
      if (ledger_.all_drained()) finish(StreamStatus::Completed, "completed");
    });
    return false;
  }
  if (write_.piece->check_error) {
    if (request().check == CheckMode::Strict) {
      finish(StreamStatus::Rejected, request().program.string() + ":" + *write_.piece->check_error + " (not sent)");
      return false;
    }
    spdlog::warn("{}:{} (sent anyway: --check warn)", request().program.string(), *write_.piece->check_error);
  }
  return true;
}

void StreamJob::on_written(std::size_t bytes) {
  const auto now = Clock::now();
  if (ledger_.written_bytes() > 0 && now > pacer_.drained_at()) {
    const double gap = seconds_between(pacer_.drained_at(), now);
    write_.idle_s += gap;
    if (gap > 0.001) ++write_.late;
  }
  pacer_.on_written(bytes, now);
  ledger_.on_written(bytes);
  write_.piece_pos += bytes;
  if (write_.piece_pos != write_.piece->bytes.size() || write_.piece->kind != WirePiece::Kind::Program) return;
  ledger_.on_block_written(write_.piece->line, write_.piece->resume_point);
  if (write_.piece->resume_point || journal_.due_by_bytes(ledger_)) {
    update_drained(now);
    record_progress(now);  // durable at every resume point and every KiB; on failure the send has ended
  }
}

// A progress record, durable; a journal that fails (a write refused by the disk) ends the send at once:
// nothing more is sent that the journal could not record.
bool StreamJob::record_progress(Clock::time_point now) {
  try {
    journal_.record(ledger_, elapsed_s(now), true);
    return true;
  } catch (const std::exception& e) {
    finish(StreamStatus::WriteError, std::string("journal: ") + e.what());
    return false;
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
  const auto& port = request().port;
  const double in_state = flow_.seconds_in_state(now);
  switch (holds_.on_tick(flow_.state(), in_state, dt)) {
    case HoldWatch::Verdict::Abort:
      finish(StreamStatus::XoffTimeout, "held by XOFF for " + std::to_string(long(in_state)) + " s: aborted");
      return;
    case HoldWatch::Verdict::NoStart:
      finish(StreamStatus::StartTimeout, "no XON from the control within " + std::to_string(long(in_state)) + " s");
      return;
    case HoldWatch::Verdict::Warn:
      spdlog::warn("held by XOFF for {:.0f} s (feed hold or a control alarm?): still waiting", in_state);
      break;
    case HoldWatch::Verdict::Sending:
      break;
  }
  if (write_.in_flight && seconds_between(write_.started, now) >= port.write_timeout_s) {
    finish(StreamStatus::LineLost, "a write made no progress for " + std::to_string(long(port.write_timeout_s)) + " s");
    return;
  }
  // At least once a second: a progress record, fsynced (only when something moved since the last one).
  if (journal_.due(ledger_, now) && !record_progress(now)) return;
  const double rate = ledger_.smoothed_rate(dt);
  parts_->display->update(
      {ledger_.written_bytes(), parts_->total_wire_bytes, ledger_.last_line_written(), rate, flow_.state(), in_state},
      now);
  if (request().on_progress) {
    request().on_progress({ledger_.blocks_written(), ledger_.written_bytes(), parts_->total_wire_bytes,
                           flow_.xoff_count(), flow_.state() == FlowState::Held, ledger_.executing_line()});
  }
  if (request().stop_requested && stop_reason_.empty() && request().stop_requested()) {
    request_stop("cancelled");
    if (finished_) return;
  }
  if (write_.all_written && ledger_.all_drained()) {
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
  if (!stop_reason_.empty() || !flow_.may_send() || write_.all_written) {
    finish(StreamStatus::Interrupted, (by == "cancelled" ? std::string("cancelled") : "interrupted by " + by));
    return;
  }
  stop_reason_ = by;
  if (!write_.in_flight && write_.piece_done()) {
    pace_timer_.cancel();
    write_.timer_armed = false;
    do_write();
  }
}

}  // namespace dnc
