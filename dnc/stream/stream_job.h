#pragma once
// StreamJob: the handlers of one send on an Asio executor (its own io_context in run_stream, a strand of the
// service's shared loop there): the port's descriptor, a pacing timer, a 100 ms tick and SIGINT/SIGTERM,
// after asio's chat_client: ONE async_write in flight, the next one started from its completion handler,
// and only while the XON/XOFF state machine releases the line and the pacer has room.
//
//   readable ──read all waiting──> XonXoff ──released──> do_write ──read all waiting (an XOFF that came
//                                                            │       during a stall stops this write)
//                                                            │──pacer room?──no──> pace timer ──> do_write
//                                                            │ yes
//                                        async_write(<= chunk) ──done──> account, journal, do_write
//   tick: drained bytes/blocks, journal fsync >= 1/s, XOFF warn/abort, write timeout, progress, completion
//   signal: stop at the next block boundary (at once when held)
// Every byte is read by the job's own handlers (wait for readable, then a non-blocking read), so the
// XON/XOFF state machine sees the control's bytes in order whichever handler reads them.
// Every handler holds the job (shared_from_this): it lives until the last of them has run. Its parts: the
// SendLedger (written and drained, block by block), the HoldWatch (XOFF warn and abort), the ProgressJournal.
#include <utility>  // before Asio: Boost 1.74 awaitable.hpp uses std::exchange without it

#include <boost/asio.hpp>

#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "dnc/flow/pacer.h"
#include "dnc/flow/xon_xoff.h"
#include "dnc/journal/journal_writer.h"
#include "dnc/port/line.h"
#include "dnc/stream/hold_watch.h"
#include "dnc/stream/program_feed.h"
#include "dnc/stream/progress_display.h"
#include "dnc/stream/progress_journal.h"
#include "dnc/stream/send_ledger.h"
#include "dnc/stream/stream_request.h"

namespace dnc {

/// What a send needs once it is set up (run_stream.cpp prepares it): owned by the job that sends it.
struct StreamParts {
  StreamRequest request;
  std::unique_ptr<Line> line;
  std::unique_ptr<JournalWriter> journal;
  std::unique_ptr<BlockChecker> checker;
  std::unique_ptr<ProgramFeed> feed;
  std::unique_ptr<ProgressDisplay> display;
  std::filesystem::path journal_path;
  int segment = 0;
  std::uintmax_t total_wire_bytes = 0;
  double cpu_before_s = 0;  // the process's CPU time when the send was set up
};

class StreamJob : public std::enable_shared_from_this<StreamJob> {
 public:
  using Done = std::function<void(const StreamOutcome&)>;
  StreamJob(std::unique_ptr<StreamParts> parts, const boost::asio::any_io_executor& executor);
  ~StreamJob();

  /// Starts the handlers; `done` is posted to the executor with the outcome once the send has ended and
  /// its journal is closed out.
  void start(Done done);

 private:
  using Clock = std::chrono::steady_clock;
  // The write side: the piece of the program on its way out, and how the writes keep up with the wire.
  struct Writing {
    std::optional<WirePiece> piece;
    std::size_t piece_pos = 0;
    bool in_flight = false;    // one async_write at a time
    bool timer_armed = false;  // waiting for pacer room (or for the last bytes to drain)
    bool all_written = false;
    Clock::time_point started{}, first{};
    double idle_s = 0;  // modelled wire idle while we had data (late wake-ups), for the log
    std::size_t late = 0;
    bool piece_done() const { return !piece || piece_pos == piece->bytes.size(); }
  };

  // stream_job.cpp: the handlers.
  void wait_readable();
  bool read_waiting();  // false: the line is gone (the job has finished)
  void on_received(std::size_t n);
  void do_write();
  bool next_piece();  // false: nothing to write now (the end, a stop, or a refused block)
  void on_written(std::size_t bytes);
  bool record_progress(Clock::time_point now);  // false: the journal failed and the send has ended
  void arm_tick();
  void on_tick();
  void on_signal(int signal_number);
  void request_stop(const std::string& by);
  // stream_job_close.cpp: the accounting and how a send ends.
  void update_drained(Clock::time_point now);
  double elapsed_s(Clock::time_point now) const;
  void drain_then_finish(StreamStatus status, const std::string& reason);  // once the wire has it all
  void finish(StreamStatus status, const std::string& reason);

  const StreamRequest& request() const { return parts_->request; }
  Line& line() { return *parts_->line; }

  std::unique_ptr<StreamParts> parts_;  // the line, the feed, the journal, the display: owned here
  Done done_;
  boost::asio::posix::stream_descriptor port_;
  boost::asio::steady_timer pace_timer_;
  boost::asio::steady_timer tick_timer_;
  boost::asio::signal_set signals_;
  XonXoff flow_;
  Pacer pacer_;
  std::array<char, 256> rx_{};
  Writing write_;
  SendLedger ledger_;
  HoldWatch holds_;
  ProgressJournal journal_;
  std::string stop_reason_;  // who asked to stop ("SIGINT", "SIGTERM", "cancelled"); empty: nobody
  bool finished_ = false;
  Clock::time_point last_tick_{};
  StreamOutcome outcome_;
};

}  // namespace dnc
