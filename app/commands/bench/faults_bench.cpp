// `spiraldnc bench faults --runs N [--seed S] [--baud B] [--kinds LIST] [--programs P] [--keep DIR]`: the fault
// campaign. Each run streams a program to the simulator, injects one fault at a seeded byte or block,
// recovers as a user would and is judged from what the controller executed (app/jobs/fault_run.h). One JSON
// line per run, then one for the campaign:
//   {"runs":1000,"completed":1000,"blocks_lost":0,"blocks_repeated_outside_overlap":0,"unsafe_reentries":0,
//    "hangs":0,"crashes":0,"by_kind":{...},"failures":[{"kind":...,"seed":...,"why":...}],"seconds":...}
// Exit 0 when every run is clean, 1 otherwise. `--replay SEED --kinds K` runs that one run again.
#include <tbb/parallel_for.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <optional>
#include <sstream>

#include "app/commands/bench/bench_report.h"
#include "app/commands/bench/bench_table.h"
#include "app/jobs/fault_programs.h"
#include "app/jobs/fault_run.h"
#include "app/threads_option.h"
#include "common/error.h"
#include "common/machine_profile.h"
#include "common/port_profile.h"

namespace app {
namespace {

namespace fs = std::filesystem;

struct BenchOptions {
  int runs = 100;
  std::uint64_t seed = 1;
  int baud = 115200;
  std::string kinds = "all";
  std::string programs = "all";  // all, sample (the bundled sample's, planned) or foreign
  double speed = 100;
  std::string keep;  // folder for the runs' files (failed runs are kept there); default: a temporary one
  std::optional<std::uint64_t> replay;
};

// The campaign's totals, added to as runs end (from several threads).
class CampaignTotals {
 public:
  void add(const FaultRunResult& r) {
    std::lock_guard<std::mutex> lock(mutex_);
    ++runs_;
    completed_ += r.completed;
    lost_ += r.verdict.blocks_lost;
    repeated_ += r.verdict.blocks_repeated_outside_overlap;
    corrupted_ += r.verdict.blocks_corrupted;
    unsafe_ += r.verdict.unsafe_reentries;
    overlap_max_ = std::max(overlap_max_, r.verdict.overlap_bytes_max);
    hangs_ += r.hang;
    crashes_ += r.crash;
    auto& kind = by_kind_[to_string(r.kind)];
    kind.first += 1;
    kind.second += r.clean();
    if (!r.clean()) failures_.push_back({{"kind", to_string(r.kind)}, {"seed", r.seed}, {"why", r.why}});
    print_bench_line(r.to_json());
  }

  nlohmann::ordered_json to_json(double seconds) const {
    nlohmann::ordered_json j;
    j["runs"] = runs_;
    j["completed"] = completed_;
    j["blocks_lost"] = lost_;
    j["blocks_repeated_outside_overlap"] = repeated_;
    j["blocks_corrupted"] = corrupted_;
    j["unsafe_reentries"] = unsafe_;
    j["overlap_bytes_max"] = overlap_max_;
    j["hangs"] = hangs_;
    j["crashes"] = crashes_;
    nlohmann::ordered_json kinds;
    for (const auto& [name, counts] : by_kind_) kinds[name] = {{"runs", counts.first}, {"clean", counts.second}};
    j["by_kind"] = kinds;
    j["failures"] = failures_;
    j["seconds"] = seconds;
    return j;
  }

  bool clean() const { return failures_.empty(); }

 private:
  std::mutex mutex_;
  std::size_t runs_ = 0, completed_ = 0, lost_ = 0, repeated_ = 0, corrupted_ = 0, unsafe_ = 0, hangs_ = 0,
              crashes_ = 0, overlap_max_ = 0;
  std::map<std::string, std::pair<int, int>> by_kind_;  // kind -> runs, clean runs
  nlohmann::ordered_json failures_ = nlohmann::ordered_json::array();
};

// The seed of run `index`: every choice of the run (program, byte, block) follows from it.
std::uint64_t run_seed(std::uint64_t campaign_seed, int index) {
  return campaign_seed * 1000003ULL + static_cast<std::uint64_t>(index);
}

int run(const BenchOptions& o) {
  if (o.runs < 1) throw common::InputError("--runs must be >= 1");
  if (!(o.speed > 0)) throw common::InputError("--speed must be > 0");
  if (!common::is_standard_baud(o.baud))
    throw common::InputError("--baud " + std::to_string(o.baud) + ": not a standard rate");
  require_program_choice(o.programs);
  const std::vector<FaultKind> kinds = parse_fault_kinds(o.kinds);
  const bool temporary = o.keep.empty();
  const fs::path dir = temporary ? fs::temp_directory_path() / ("spiraldnc-bench-faults-" + std::to_string(::getpid()))
                                 : fs::path(o.keep);
  fs::create_directories(dir);
  const BenchClock clock;
  const FaultBench bench = fault_bench_setup(dir, o.baud, o.speed);
  const std::vector<FaultProgram> programs = fault_programs(bench, dir, o.programs);
  CampaignTotals totals;
  auto one = [&](int index, std::uint64_t seed) {
    const FaultKind kind = kinds[static_cast<std::size_t>(index) % kinds.size()];
    const FaultProgram& program = programs[(seed / 7) % programs.size()];
    const fs::path run_dir = dir / ("run-" + std::to_string(seed));
    const FaultRunResult r = run_fault(bench, program, kind, seed, run_dir);
    if (r.clean()) fs::remove_all(run_dir);
    totals.add(r);
  };
  if (o.replay) {
    one(0, *o.replay);
  } else {
    tbb::parallel_for(0, o.runs, [&](int i) { one(i, run_seed(o.seed, i)); });
  }
  print_bench_line(totals.to_json(clock.wall_s()));
  if (temporary && totals.clean()) fs::remove_all(dir);
  return totals.clean() ? common::kExitOk : common::kExitRuntime;
}

}  // namespace

void add_faults_bench(CLI::App& bench, CommandTable& table) {
  CLI::App* c = register_bench<BenchOptions>(
      bench, table, "faults", "Fault campaign: interrupted jobs resumed, judged from the controller's trace",
      [](CLI::App& c, BenchOptions& o) {
        c.add_option("--runs", o.runs, "Runs (each one fault)")->capture_default_str();
        c.add_option("--seed", o.seed, "Campaign seed (run i uses seed * 1000003 + i)")->capture_default_str();
        c.add_option("--baud", o.baud, "Line rate")->capture_default_str();
        c.add_option("--kinds", o.kinds,
                     "all, or a comma list of: line-cut, reset, power-off, sigkill, sigstop, noise, journal-full, "
                     "truncated-journal, two-faults")
            ->capture_default_str();
        c.add_option("--programs", o.programs, "all, sample (the bundled sample's, planned first) or foreign")
            ->capture_default_str();
        c.add_option("--speed", o.speed, "Simulated execution K times faster than real time")->capture_default_str();
        c.add_option("--keep", o.keep, "Folder for the runs' files (failed runs stay there)");
        c.add_option("--replay", o.replay, "Run the one run of this seed again (with its --kinds)");
      },
      run);
  add_threads_option(*c);
}

}  // namespace app
