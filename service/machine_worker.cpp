#include "service/machine_worker.h"

#include <spdlog/spdlog.h>

#include <chrono>
#include <filesystem>

#include "common/error.h"
#include "dnc/journal/journal_reader.h"
#include "dnc/port/serial_line.h"
#include "dnc/resume/restart_point.h"
#include "dnc/resume/resume_job.h"
#include "dnc/stream/stream_job.h"
#include "dnc/stream/stream_session.h"

namespace service {
namespace {

constexpr auto kStoreEvery = std::chrono::milliseconds(500);  // the store's progress figures; the queue: 2 x

// A machine whose job was cut short waits for a person before the next job: its state says why.
bool waits_for_a_person(const std::string& state) {
  return state == "interrupted" || state == "offline" || state == "alarm";
}

// interrupted: the service stopped the send; alarm: the control held the line past xoff_abort_s (an alarm or
// a feed hold nobody released); offline: the line is gone or refuses data.
const char* machine_state_after(dnc::StreamStatus status) {
  switch (status) {
    case dnc::StreamStatus::Interrupted:
      return "interrupted";
    case dnc::StreamStatus::XoffTimeout:
      return "alarm";
    default:
      return "offline";
  }
}

}  // namespace

std::optional<std::int64_t> restart_line_of(const JobEntry& job, const common::MachineProfile& profile) {
  try {
    const dnc::JournalState journal = dnc::read_journal(job.journal);
    const dnc::RestartChoice choice = dnc::choose_restart(journal, job.program, profile, {});
    return static_cast<std::int64_t>(choice.restart_line);
  } catch (const std::exception& e) {
    spdlog::warn("job {}: no restart point ({})", job.id, e.what());
    return std::nullopt;
  }
}

MachineWorker::MachineWorker(const MachineEntry& machine, JobStore& store, EventLoop& loop)
    : machine_(machine),
      port_(common::load_port_profile(machine.port_profile)),
      profile_(common::load_machine_profile(machine.profile)),
      store_(store),
      strand_(boost::asio::make_strand(loop.loop())),
      work_(boost::asio::make_strand(loop.work())),
      timer_(work_) {
  if (machine_.baud > 0) port_.baud = machine_.baud;
  status_.name = machine_.name;
  boost::asio::post(work_, [this] { arm_timer(); });
}

MachineWorker::~MachineWorker() { stop(); }

void MachineWorker::begin_stop() { stopping_ = true; }

void MachineWorker::stop() {
  stopping_ = true;
  std::unique_lock lock(mutex_);
  idle_.wait(lock, [this] { return !busy_; });  // a send notices within a tick (100 ms), then drains
}

void MachineWorker::wake() {
  boost::asio::post(work_, [this] { look_at_queue(true); });
}

bool MachineWorker::cancel(std::int64_t job) {
  std::lock_guard lock(mutex_);
  if (status_.job != job || (status_.state != "streaming" && status_.state != "held")) return false;
  cancel_ = true;
  return true;
}

MachineStatus MachineWorker::status() const {
  std::lock_guard lock(mutex_);
  MachineStatus s = status_;
  if (live_.sending) {
    s.progress = live_.read();
    if (s.state == "streaming" && s.progress.held) s.state = "held";
  }
  return s;
}

void LiveProgress::write(const dnc::StreamProgress& p) {
  blocks_written.store(p.blocks_written, std::memory_order_relaxed);
  wire_bytes.store(p.wire_bytes, std::memory_order_relaxed);
  total_wire_bytes.store(p.total_wire_bytes, std::memory_order_relaxed);
  xoff_count.store(p.xoff_count, std::memory_order_relaxed);
  held.store(p.held, std::memory_order_relaxed);
  executing_line.store(p.executing_line, std::memory_order_relaxed);
}

dnc::StreamProgress LiveProgress::read() const {
  dnc::StreamProgress p;
  p.blocks_written = blocks_written.load(std::memory_order_relaxed);
  p.wire_bytes = wire_bytes.load(std::memory_order_relaxed);
  p.total_wire_bytes = total_wire_bytes.load(std::memory_order_relaxed);
  p.xoff_count = xoff_count.load(std::memory_order_relaxed);
  p.held = held.load(std::memory_order_relaxed);
  p.executing_line = executing_line.load(std::memory_order_relaxed);
  return p;
}

void MachineWorker::set_status(const std::string& state, const std::string& reason) {
  std::lock_guard lock(mutex_);
  status_.state = state;
  status_.reason = reason;
}

// Every 500 ms in the work pool: the progress of the send into the store; every second, the queue.
void MachineWorker::arm_timer() {
  timer_.expires_after(kStoreEvery);
  timer_.async_wait([this](const boost::system::error_code& ec) {
    if (ec || stopping_) return;
    store_progress();
    if (++ticks_ % 2 == 0) look_at_queue(false);
    arm_timer();
  });
}

void MachineWorker::store_progress() {
  std::optional<std::int64_t> job;
  {
    std::lock_guard lock(mutex_);
    if (live_.sending) job = status_.job;
  }
  if (!job) return;
  const dnc::StreamProgress p = live_.read();
  store_.set_progress(*job, {p.blocks_written, p.wire_bytes, p.xoff_count});
}

void MachineWorker::look_at_queue(bool woken) {
  {
    std::lock_guard lock(mutex_);
    if (busy_ || stopping_) return;
    // A machine left interrupted or offline waits for a person (a new or resumed job wakes it).
    if (!woken && waits_for_a_person(status_.state)) return;
    busy_ = true;
  }
  take_next();
}

void MachineWorker::take_next() {
  const std::optional<JobEntry> job = stopping_ ? std::nullopt : store_.next_queued(machine_.name);
  if (!job) {
    job_over(false);
    return;
  }
  {
    std::lock_guard lock(mutex_);
    status_.state = "streaming";
    status_.reason.clear();
    status_.job = job->id;
    status_.progress = {};
  }
  cancel_ = false;
  store_.set_state(job->id, JobState::Streaming);
  spdlog::info("{}: job {} streaming {}", machine_.name, job->id, job->program.string());
  start(*job);
}

void MachineWorker::start(const JobEntry& job) {
  std::unique_ptr<dnc::StreamParts> parts;
  try {
    if (!dnc::is_network_port(machine_.port)) dnc::require_tty(machine_.port);
  } catch (const std::exception& e) {  // unplugged, switched off, taken by someone else
    store_.set_state(job.id, JobState::Interrupted, e.what(), restart_line_of(job, profile_));
    set_status("offline", e.what());
    job_over(true);
    return;
  }
  try {
    parts = dnc::prepare_stream(request_for(job));
  } catch (const common::InputError& e) {  // refused before a byte was sent: the program or its journal
    store_.set_state(job.id, JobState::Failed, e.what());
    set_status("idle", e.what());
    job_over(true);
    return;
  } catch (const std::exception& e) {  // the port: unplugged, switched off, busy, refused
    store_.set_state(job.id, JobState::Interrupted, e.what(), restart_line_of(job, profile_));
    set_status("offline", e.what());
    job_over(true);
    return;
  }
  live_.write({});
  live_.sending = true;
  dnc::start_stream(std::move(parts), strand_, [this, job](const dnc::StreamOutcome& outcome) {
    live_.sending = false;
    boost::asio::post(work_, [this, job, outcome] {
      record_end(job, outcome);
      job_over(true);
    });
  });
}

dnc::StreamRequest MachineWorker::request_for(const JobEntry& job) {
  dnc::StreamRequest s;
  if (job.interruptions > 0 && std::filesystem::exists(job.journal)) {
    dnc::ResumeRequest r;
    r.journal = job.journal;
    r.device = machine_.port;
    r.port = port_;
    r.machine = profile_;
    r.progress = dnc::ProgressStyle::None;
    s = dnc::plan_resume(r).stream;
  } else {
    s.program = job.program;
    s.device = machine_.port;
    s.port = port_;
    s.machine = profile_;
    s.journal = job.journal;
  }
  s.progress = dnc::ProgressStyle::None;
  s.stop_on_signals = false;  // the service stops every machine itself
  s.stop_requested = [this] { return cancel_.load() || stopping_.load(); };
  // On the loop: atomics only. A lock or a post shared with the work pool's ordinary-priority threads would
  // let one of them, preempted, hold up every machine's line (priority inversion).
  s.on_progress = [this](const dnc::StreamProgress& p) { live_.write(p); };
  return s;
}

// The machine is free again: after a job, the next queued one starts unless it was left interrupted or offline.
void MachineWorker::job_over(bool after_job) {
  bool next = false;
  {
    std::lock_guard lock(mutex_);
    busy_ = false;
    next = after_job && !stopping_ && !waits_for_a_person(status_.state);
  }
  idle_.notify_all();
  if (next) boost::asio::post(work_, [this] { look_at_queue(false); });
}

void MachineWorker::record_end(const JobEntry& job, const dnc::StreamOutcome& outcome) {
  store_.set_progress(job.id, {outcome.blocks_written, outcome.wire_bytes, outcome.xoff_count});
  if (outcome.wire_bytes > 0) store_.set_line_fraction(job.id, outcome.line_efficiency);
  {
    std::lock_guard lock(mutex_);
    status_.progress = live_.read();  // the last figures the send told, completed by its outcome
    status_.progress.held = false;
    status_.progress.blocks_written = outcome.blocks_written;
    status_.progress.wire_bytes = outcome.wire_bytes;
    status_.progress.xoff_count = outcome.xoff_count;
    if (outcome.status == dnc::StreamStatus::Completed) status_.progress.total_wire_bytes = outcome.wire_bytes;
  }
  switch (outcome.status) {
    case dnc::StreamStatus::Completed:
      store_.set_state(job.id, JobState::Completed, outcome.reason);
      set_status("idle");
      break;
    case dnc::StreamStatus::Rejected:
      store_.set_state(job.id, JobState::Failed, outcome.reason);
      set_status("idle", outcome.reason);
      break;
    case dnc::StreamStatus::Interrupted:
      if (cancel_) {
        store_.set_state(job.id, JobState::Cancelled, outcome.reason + " (the retract is the operator's)");
        set_status("idle");
        break;
      }
      [[fallthrough]];  // the service is stopping: the job continues on a person's resume
    default:
      store_.set_state(job.id, JobState::Interrupted, outcome.reason, restart_line_of(job, profile_));
      set_status(machine_state_after(outcome.status), outcome.reason);
      break;
  }
  spdlog::info("{}: job {} {}: {}", machine_.name, job.id, dnc::to_string(outcome.status), outcome.reason);
}

}  // namespace service
