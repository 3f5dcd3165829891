#pragma once
// ShopService: the shop's machines, their queue and the jobs' files, behind the operations the HTTP API
// offers. At start it opens the job store in the data folder and marks every job the previous process left
// streaming as `interrupted`, with its restart point from the journal: it continues only when a person
// asks (POST /api/jobs/ID/resume), since the machine may have been touched meanwhile.
//
//   data_dir/jobs.db                  the job store (SQLite)
//   data_dir/programs/J<n>.mpf        each uploaded program, written atomically; its journal beside it
//   data_dir/programs/J<n>.mpf.dryrun/ a dry run's files (program, traces, verify.json, errormap.png)
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "service/event_loop.h"
#include "service/job_store.h"
#include "service/machine_worker.h"
#include "service/shop_config.h"

namespace service {

/// Why an operation was refused: the HTTP status it maps to and one line of reason.
struct Refusal {
  int http_status = 400;
  std::string reason;
};

/// Plans `mesh` (an STL the upload brought) for `machine` with `options` (name -> value, as `plan`'s options
/// without the dashes: scallop, radius, strategy, ...) and writes the program to `program`. With the option
/// `dryrun`, the program is first run against a simulated control and verified against the mesh (as
/// `spiraldnc dryrun` does, its files in `program` + ".dryrun/"): the record says what it found. Throws
/// InputError for bad options, a mesh that does not load, or a dry run that would scrap the part. Given by the
/// command line (app), which owns planning.
using Planner = std::function<DryRunRecord(const std::filesystem::path& mesh, const MachineEntry& machine,
                                           const std::map<std::string, std::string>& options,
                                           const std::filesystem::path& program)>;

class ShopService {
 public:
  /// Opens the store, recovers what the last process left streaming, and starts every machine on one event
  /// loop run by `threads` threads (0: loop_threads_for(machines); see event_loop.h).
  explicit ShopService(ShopConfig config, unsigned threads = 0);
  ~ShopService();  // every send stopped at a block boundary (interrupted, to resume), then the loop

  /// The event loop the machines run on; the HTTP API serves on it too.
  EventLoop& loop() { return *loop_; }

  const ShopConfig& config() const { return config_; }
  std::vector<MachineStatus> machines() const;

  /// Checks `program` as the streamer's strict check would and queues it for `machine`: the job's id, or a
  /// refusal (404 unknown machine, 413 over the upload limit, 422 a block the check refuses, with its line
  /// and column).
  std::variant<std::int64_t, Refusal> submit(const std::string& machine, const std::string& program);
  /// Plans the uploaded mesh with the planner and queues the program it wrote: as submit(), and 400 when no
  /// planner is set, 422 for options or a mesh the planner refuses.
  std::variant<std::int64_t, Refusal> submit_mesh(const std::string& machine, const std::string& mesh,
                                                  const std::map<std::string, std::string>& options);
  void set_planner(Planner planner) { planner_ = std::move(planner); }
  std::optional<JobEntry> job(std::int64_t id) const;
  std::vector<JobEntry> jobs() const;
  /// An interrupted job queued again (it resumes from its journal); 404 / 409 otherwise.
  std::optional<Refusal> resume(std::int64_t id);
  /// A queued job cancelled, or a streaming one stopped at its next block boundary; 404 / 409 otherwise.
  std::optional<Refusal> cancel(std::int64_t id);

 private:
  void recover();
  std::filesystem::path next_file(const std::string& extension);
  std::variant<std::int64_t, Refusal> queue_checked(const MachineEntry& m, const std::filesystem::path& file);
  MachineWorker* worker(const std::string& name) const;
  JobEntry with_hold(JobEntry job) const;
  const MachineEntry* entry(const std::string& name) const;

  ShopConfig config_;
  std::unique_ptr<JobStore> store_;
  std::unique_ptr<EventLoop> loop_;  // before the workers: it outlives them
  std::vector<std::unique_ptr<MachineWorker>> workers_;
  std::mutex submit_mutex_;
  Planner planner_;
};

}  // namespace service
