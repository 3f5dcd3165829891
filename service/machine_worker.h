#pragma once
// MachineWorker: one machine of the shop: takes its queued jobs one after another from the JobStore and
// streams each with the same code as `spiraldnc stream` (a job that was interrupted continues as
// `spiraldnc resume` does: the restart point from its journal, the safe re-entry first). Every machine's
// send runs on the service's one event loop, on a strand of its own; what blocks (setting a send up, the
// store's writes, the restart point) runs in the work pool, in order per machine. So one machine's fault,
// or its slow disk work, never stalls another's line.
//
//   wake / 1 s timer ──(idle)──> work: next queued job, prepare_stream ──> loop: start_stream ... done
//                                        │ refused, port missing                              │
//                                        v                                                    v
//                                 failed | interrupted (offline)              work: record the ending, next job
//
//   queued ──send──> completed | cancelled (at a block boundary) | interrupted (restart point recorded; the
//                    machine interrupted when the service stopped, alarm when the control held the line past
//                    xoff_abort_s, offline when the line was lost) | failed (refused program)
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>

#include <boost/asio/steady_timer.hpp>
#include <boost/asio/strand.hpp>

#include "common/machine_profile.h"
#include "common/port_profile.h"
#include "dnc/stream/stream_request.h"
#include "service/event_loop.h"
#include "service/job_store.h"
#include "service/shop_config.h"

namespace service {

/// A machine as the API shows it.
struct MachineStatus {
  std::string name;
  std::string state = "idle";       // idle | streaming | held | interrupted | alarm | offline
  std::optional<std::int64_t> job;  // the job streaming now, or the last one
  dnc::StreamProgress progress;
  std::string reason;  // why it is interrupted or offline
};

/// The send's figures as the loop last told them, read by the API and the store without a lock.
struct LiveProgress {
  std::atomic<bool> sending{false};
  std::atomic<std::size_t> blocks_written{0};
  std::atomic<std::uintmax_t> wire_bytes{0};
  std::atomic<std::uintmax_t> total_wire_bytes{0};
  std::atomic<std::size_t> xoff_count{0};
  std::atomic<bool> held{false};
  std::atomic<std::size_t> executing_line{0};
  void write(const dnc::StreamProgress& p);
  dnc::StreamProgress read() const;
};

class MachineWorker {
 public:
  /// Reads the machine's profiles (throws InputError) and looks at its queue once a second on `loop`.
  MachineWorker(const MachineEntry& machine, JobStore& store, EventLoop& loop);
  ~MachineWorker();  // stop() first
  MachineWorker(const MachineWorker&) = delete;
  MachineWorker& operator=(const MachineWorker&) = delete;

  /// Looks at the queue again (a job was added or resumed).
  void wake();
  /// Stops `job` at its next block boundary when it is the one streaming; false when it is not.
  bool cancel(std::int64_t job);
  MachineStatus status() const;
  const std::string& name() const { return machine_.name; }
  /// Stops the send at its next block boundary (the job stays interrupted, to resume) and waits until the
  /// machine has recorded it; no job starts after.
  void stop();
  /// stop() without the wait: every machine of a shop is told first, then each is waited for.
  void begin_stop();

 private:
  void look_at_queue(bool woken);  // in the work pool, in order (as the rest below)
  void take_next();
  void start(const JobEntry& job);  // in the work pool: prepare, then the send on the strand
  dnc::StreamRequest request_for(const JobEntry& job);
  void store_progress();
  void record_end(const JobEntry& job, const dnc::StreamOutcome& outcome);
  void job_over(bool after_job);
  void arm_timer();
  void set_status(const std::string& state, const std::string& reason = "");

  MachineEntry machine_;
  common::PortProfile port_;
  common::MachineProfile profile_;
  JobStore& store_;
  boost::asio::strand<boost::asio::io_context::executor_type> strand_;  // the send, on the loop
  boost::asio::strand<boost::asio::thread_pool::executor_type> work_;   // everything else, in order
  boost::asio::steady_timer timer_;                                     // store and queue, on work_
  unsigned ticks_ = 0;
  LiveProgress live_;
  mutable std::mutex mutex_;
  std::condition_variable idle_;
  bool busy_ = false;  // a job is being set up, sent or recorded
  std::atomic<bool> cancel_{false};
  std::atomic<bool> stopping_{false};
  MachineStatus status_;
};

/// Where an interrupted job would restart: the line from its journal (as `spiraldnc resume` chooses it),
/// or nothing when the journal is missing or unreadable.
std::optional<std::int64_t> restart_line_of(const JobEntry& job, const common::MachineProfile& profile);

}  // namespace service
