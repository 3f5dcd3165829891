#include "service/shop_service.h"

#include <spdlog/spdlog.h>
#include <sys/stat.h>

#include <sstream>
#include <variant>

#include "common/atomic_file.h"
#include "common/error.h"
#include "common/machine_profile.h"
#include "engine/gcode/dialect.h"
#include "engine/gcode/program_reader.h"

namespace service {
namespace {

namespace fs = std::filesystem;

}  // namespace

ShopService::ShopService(ShopConfig config, unsigned threads) : config_(std::move(config)) {
  const fs::path& data = config_.service.data_dir;
  std::error_code ec;
  fs::create_directories(data / "programs", ec);
  if (ec) throw common::RuntimeError(data.string() + ": cannot create the data folder (" + ec.message() + ")");
  ::chmod(data.c_str(), 0700);
  store_ = std::make_unique<JobStore>(data / "jobs.db");
  recover();
  loop_ = std::make_unique<EventLoop>(threads > 0 ? threads : loop_threads_for(config_.machines.size()));
  for (const MachineEntry& m : config_.machines) {
    workers_.push_back(std::make_unique<MachineWorker>(m, *store_, *loop_));
  }
  for (auto& w : workers_) w->wake();
}

ShopService::~ShopService() {
  for (auto& w : workers_) w->begin_stop();
  for (auto& w : workers_) w->stop();
  loop_->stop();  // no handler runs after this, so the workers can go
  workers_.clear();
}

void ShopService::recover() {
  for (const JobEntry& job : store_->left_running()) {
    const MachineEntry* m = entry(job.machine);
    const auto restart =
        m ? restart_line_of(job, common::load_machine_profile(m->profile)) : std::optional<std::int64_t>{};
    store_->set_state(job.id, JobState::Interrupted, "the service stopped while the job streamed", restart);
    spdlog::warn("job {} on {}: interrupted by the service's stop; restart at line {}", job.id, job.machine,
                 restart ? std::to_string(*restart) : "?");
  }
}

const MachineEntry* ShopService::entry(const std::string& name) const {
  for (const MachineEntry& m : config_.machines)
    if (m.name == name) return &m;
  return nullptr;
}

MachineWorker* ShopService::worker(const std::string& name) const {
  for (const auto& w : workers_)
    if (w->name() == name) return w.get();
  return nullptr;
}

std::vector<MachineStatus> ShopService::machines() const {
  std::vector<MachineStatus> out;
  for (const auto& w : workers_) out.push_back(w->status());
  return out;
}

// A file name of the service's own (J<n>.<extension>): nothing an upload says reaches a path.
fs::path ShopService::next_file(const std::string& extension) {
  for (auto k = static_cast<std::size_t>(store_->newest_id()) + 1;; ++k) {
    std::string name(1, 'J');
    name.append(std::to_string(k)).append(extension);
    const fs::path file = config_.service.data_dir / "programs" / name;
    if (!fs::exists(file)) return file;
  }
}

// The strict check of the streamer on the stored program, then the queue.
std::variant<std::int64_t, Refusal> ShopService::queue_checked(const MachineEntry& m, const fs::path& file) {
  engine::DiscardMoves ignore;
  engine::ReadOptions options;
  options.limits = engine::dialect_limits_for(common::load_machine_profile(m.profile));
  const engine::ReadResult read = engine::read_program_file(file, ignore, options);
  if (!read.ok()) return Refusal{422, read.errors.front().message()};
  if (!read.program_end_seen) return Refusal{422, "the program has no end (M2 or M30)"};
  fs::path journal = file;
  journal += ".journal";
  const std::int64_t id = store_->add(m.name, file, journal);
  worker(m.name)->wake();
  return id;
}

std::variant<std::int64_t, Refusal> ShopService::submit(const std::string& machine, const std::string& program) {
  const MachineEntry* m = entry(machine);
  if (!m) return Refusal{404, "unknown machine '" + machine + "'"};
  if (program.size() > config_.service.max_upload_bytes) {
    return Refusal{413, "the program has " + std::to_string(program.size()) + " bytes; the limit is " +
                            std::to_string(config_.service.max_upload_bytes)};
  }
  std::lock_guard lock(submit_mutex_);
  const fs::path file = next_file(".mpf");
  common::write_file_atomically(file, program);
  auto queued = queue_checked(*m, file);
  if (std::holds_alternative<Refusal>(queued)) fs::remove(file);
  return queued;
}

std::variant<std::int64_t, Refusal> ShopService::submit_mesh(const std::string& machine, const std::string& mesh,
                                                             const std::map<std::string, std::string>& options) {
  const MachineEntry* m = entry(machine);
  if (!m) return Refusal{404, "unknown machine '" + machine + "'"};
  if (!planner_) return Refusal{400, "this service does not plan meshes"};
  if (mesh.size() > config_.service.max_upload_bytes)
    return Refusal{413, "the mesh has " + std::to_string(mesh.size()) + " bytes; the limit is " +
                            std::to_string(config_.service.max_upload_bytes)};
  std::lock_guard lock(submit_mutex_);
  const fs::path mesh_file = next_file(".stl");
  fs::path program = mesh_file;
  program.replace_extension(".mpf");
  common::write_file_atomically(mesh_file, mesh);
  DryRunRecord dryrun;
  try {
    dryrun = planner_(mesh_file, *m, options, program);
  } catch (const common::InputError& e) {
    fs::remove(mesh_file);
    return Refusal{422, e.what()};
  }
  auto queued = queue_checked(*m, program);
  if (const auto* id = std::get_if<std::int64_t>(&queued); id && !dryrun.summary.empty())
    store_->set_dryrun(*id, dryrun);
  return queued;
}

// A streaming job whose control holds the line right now reads `held` (the store keeps `streaming`: a hold
// is the control's, not a change of the job).
JobEntry ShopService::with_hold(JobEntry job) const {
  if (job.state != JobState::Streaming) return job;
  if (const MachineWorker* w = worker(job.machine)) {
    const MachineStatus m = w->status();
    if (m.job == job.id && m.state == "held") job.state = JobState::Held;
  }
  return job;
}

std::optional<JobEntry> ShopService::job(std::int64_t id) const {
  auto j = store_->get(id);
  if (j) j = with_hold(*j);
  return j;
}

std::vector<JobEntry> ShopService::jobs() const {
  std::vector<JobEntry> out = store_->list();
  for (JobEntry& j : out) j = with_hold(std::move(j));
  return out;
}

std::optional<Refusal> ShopService::resume(std::int64_t id) {
  const auto j = store_->get(id);
  if (!j) return Refusal{404, "no job " + std::to_string(id)};
  if (j->state != JobState::Interrupted)
    return Refusal{409, "job " + std::to_string(id) + " is " + to_string(j->state) + ", not interrupted"};
  store_->set_state(id, JobState::Queued, "resume asked");
  worker(j->machine)->wake();
  return std::nullopt;
}

std::optional<Refusal> ShopService::cancel(std::int64_t id) {
  const auto j = store_->get(id);
  if (!j) return Refusal{404, "no job " + std::to_string(id)};
  if (j->state == JobState::Queued || j->state == JobState::Interrupted) {
    store_->set_state(id, JobState::Cancelled, "cancelled before it streamed again");
    return std::nullopt;
  }
  if ((j->state == JobState::Streaming || j->state == JobState::Held) && worker(j->machine)->cancel(id))
    return std::nullopt;
  return Refusal{409, "job " + std::to_string(id) + " is " + to_string(j->state) + ": nothing to cancel"};
}

}  // namespace service
