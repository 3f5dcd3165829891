#pragma once
// JobStore: the service's queue, job states and history in one SQLite file (Debian's libsqlite3), opened in
// write-ahead-log mode with synchronous=FULL: every state change is one transaction, durable when the call
// returns, so a service killed at any moment (SIGKILL, power loss) finds each job as it last was.
//
//   queued ──> streaming <──> held ──> completed | interrupted | cancelled | failed
//                  └──────────── service restart ──> interrupted (restart point from the journal)
//   interrupted ──resume (a person asks)──> queued
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

struct sqlite3;

namespace service {

enum class JobState : std::uint8_t { Queued, Streaming, Held, Completed, Interrupted, Cancelled, Failed };
const char* to_string(JobState state);
std::optional<JobState> job_state_from(const std::string& text);

/// What a dry run before the queue found: one line, and the error map it drew.
struct DryRunRecord {
  std::string summary;             // empty: the job had no dry run
  std::filesystem::path errormap;  // the PNG (in the data folder), empty when none was drawn
};

/// One job as stored.
struct JobEntry {
  std::int64_t id = 0;
  std::string machine;
  JobState state = JobState::Queued;
  std::filesystem::path program;  // the program file (in the data folder)
  std::filesystem::path journal;  // its streaming journal
  std::string created_utc, updated_utc;
  std::uint64_t blocks_sent = 0, bytes_sent = 0, xoff_holds = 0;
  std::uint32_t interruptions = 0;
  std::optional<std::int64_t> restart_line;  // where a resume would restart (interrupted jobs)
  std::optional<double> line_fraction;       // the last send's bytes/s while not held, over the line rate
  std::string reason;                        // one line: why it ended as it did
  DryRunRecord dryrun;                       // set for a program that went through a dry run first
};

/// Progress figures of a streaming job (written at most a few times a second).
struct JobProgress {
  std::uint64_t blocks_sent = 0, bytes_sent = 0, xoff_holds = 0;
};

class JobStore {
 public:
  /// Opens (or creates) the database file; throws RuntimeError naming it when SQLite cannot.
  explicit JobStore(const std::filesystem::path& file);
  ~JobStore();
  JobStore(const JobStore&) = delete;
  JobStore& operator=(const JobStore&) = delete;

  /// Queues a job; returns its id. The journal path is chosen by the caller (beside the program).
  std::int64_t add(const std::string& machine, const std::filesystem::path& program,
                   const std::filesystem::path& journal);
  /// Moves a job to `state` with `reason`; `restart_line` for interrupted jobs. An interruption counts.
  void set_state(std::int64_t id, JobState state, const std::string& reason = "",
                 std::optional<std::int64_t> restart_line = std::nullopt);
  void set_progress(std::int64_t id, const JobProgress& progress);
  void set_line_fraction(std::int64_t id, double fraction);
  void set_dryrun(std::int64_t id, const DryRunRecord& dryrun);

  std::optional<JobEntry> get(std::int64_t id) const;
  /// Every job, newest first; only `machine`'s when given.
  std::vector<JobEntry> list(const std::optional<std::string>& machine = std::nullopt) const;
  /// The largest job id so far, 0 when there is none.
  std::int64_t newest_id() const;
  /// The oldest queued job of `machine`.
  std::optional<JobEntry> next_queued(const std::string& machine) const;
  /// After a restart: the jobs left streaming or held (their service died with them), oldest first.
  std::vector<JobEntry> left_running() const;

  /// SQLite's PRAGMA integrity_check: "ok" when the file is sound.
  std::string integrity_check() const;

 private:
  void exec(const char* sql) const;
  void add_missing_columns();
  std::vector<JobEntry> query(const std::string& where, std::int64_t bind_id, const std::string& bind_text) const;

  std::filesystem::path file_;
  sqlite3* db_ = nullptr;
};

}  // namespace service
