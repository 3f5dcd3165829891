#include "app/jobs/fault_run.h"

#include <unistd.h>

#include <chrono>
#include <csignal>
#include <fstream>
#include <memory>
#include <random>
#include <sstream>
#include <thread>

#include "common/child_process.h"
#include "common/error.h"
#include "common/machine_profile.h"
#include "common/port_profile.h"
#include "dnc/journal/journal_reader.h"
#include "dnc/resume/resume_job.h"
#include "engine/gcode/parser.h"
#include "engine/gcode/scan.h"

namespace app {
namespace {

namespace fs = std::filesystem;
using common::ChildProcess;

constexpr int kMaxResumes = 3;
constexpr const char* kPrlimit = "/usr/bin/prlimit";

struct KindName {
  FaultKind kind;
  const char* name;
};
constexpr KindName kKinds[] = {{FaultKind::LineCut, "line-cut"},
                               {FaultKind::Reset, "reset"},
                               {FaultKind::PowerOff, "power-off"},
                               {FaultKind::Kill, "sigkill"},
                               {FaultKind::Stop, "sigstop"},
                               {FaultKind::Noise, "noise"},
                               {FaultKind::JournalFull, "journal-full"},
                               {FaultKind::TruncatedJournal, "truncated-journal"},
                               {FaultKind::TwoFaults, "two-faults"}};

// A simulator of this run, on its pty, writing trace-N.csv and sim-N.json.
struct Sim {
  std::unique_ptr<ChildProcess> process;
  std::string device;
  fs::path trace, report;
};

Sim start_sim(const FaultBench& b, const fs::path& dir, int index, const std::vector<std::string>& faults,
              const std::string& start, bool parity) {
  Sim s;
  s.trace = dir / ("trace-" + std::to_string(index) + ".csv");
  s.report = dir / ("sim-" + std::to_string(index) + ".json");
  std::vector<std::string> args = {"sim",
                                   "--once",
                                   "--speed",
                                   std::to_string(b.speed),
                                   "--baud",
                                   std::to_string(b.baud),
                                   "--profile",
                                   b.machine_profile.string(),
                                   "--port-profile",
                                   (parity ? b.parity_port_profile : b.port_profile).string(),
                                   "--trace",
                                   s.trace.string(),
                                   "--report",
                                   s.report.string()};
  for (const auto& f : faults) args.insert(args.end(), {"--fault", f});
  if (!start.empty()) args.insert(args.end(), {"--start", start});
  s.process = std::make_unique<ChildProcess>(ChildProcess::self_binary(), args,
                                             (dir / ("sim-" + std::to_string(index) + ".err")).string());
  const std::string first = s.process->read_line(20);
  if (first.rfind("port: ", 0) != 0) throw common::RuntimeError("bench faults: the simulator printed '" + first + "'");
  s.device = first.substr(6);
  return s;
}

// How a control ended: where the tool stands ("x,y,z" for the next simulator's --start) and whether it ran
// the program to its end (M30): what the operator sees on the control's screen.
struct SimEnd {
  std::string stop;
  bool program_ended = false;
};

// Lets the control finish on its own (--once: program end, alarm, reset, power off, its data timeout), else
// stops it.
SimEnd finish_sim(Sim& s, double timeout_s) {
  if (s.process->wait(timeout_s) < 0) {
    s.process->signal(SIGTERM);
    s.process->wait(10);
  }
  std::ifstream in(s.report);
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.contains("position_mm"))
    throw common::RuntimeError(s.report.string() + ": the simulator wrote no report");
  const auto& p = j.at("position_mm");
  std::ostringstream text;
  text.precision(17);
  text << p.at("x").get<double>() << "," << p.at("y").get<double>() << "," << p.at("z").get<double>();
  return {text.str(), j.value("program_end_seen", false)};
}

engine::Vec3 parse_point(const std::string& text) {
  engine::Vec3 p;
  std::sscanf(text.c_str(), "%lf,%lf,%lf", &p.x, &p.y, &p.z);
  return p;
}

std::optional<dnc::ProgressRecord> last_progress(const fs::path& journal) {
  try {
    return dnc::read_journal(journal).progress;
  } catch (const std::exception&) {
    return std::nullopt;  // not written yet
  }
}

bool journal_completed(const fs::path& journal) {
  try {
    return dnc::read_journal(journal).completed();
  } catch (const std::exception&) {
    return false;
  }
}

// Cuts the journal inside its last record (power lost mid-write): resume must read the last whole one.
void truncate_last_record(const fs::path& journal, std::mt19937_64& rng) {
  std::ifstream in(journal, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (text.size() < 2) return;
  const std::size_t last_end = text.find_last_of('\n', text.size() - 1);
  if (last_end == std::string::npos || last_end == 0) return;
  const std::size_t prev_end = text.find_last_of('\n', last_end - 1);
  const std::size_t begin = prev_end == std::string::npos ? 0 : prev_end + 1;
  if (last_end - begin < 2) return;
  const std::size_t cut = begin + 1 + rng() % (last_end - begin - 1);
  fs::resize_file(journal, cut);
}

// One run's state as it goes through its steps.
class FaultRunner {
 public:
  FaultRunner(const FaultBench& bench, const FaultProgram& program, FaultKind kind, std::uint64_t seed,
              const fs::path& dir)
      : bench_(bench), program_(program), dir_(dir), rng_(seed), journal_(dir / "job.journal") {
    result_.kind = kind;
    result_.seed = seed;
    result_.program = program.path.filename().string();
  }

  FaultRunResult run() {
    fs::create_directories(dir_);
    fs::remove(journal_);
    try {
      first_send();
      if (result_.kind == FaultKind::TruncatedJournal && !journal_completed(journal_)) {
        truncate_last_record(journal_, rng_);
      }
      resumes();
      result_.completed = journal_completed(journal_) && end_.program_ended;
    } catch (const std::exception& e) {
      fail(std::string("bench: ") + e.what());
    }
    judge();
    return result_;
  }

 private:
  std::uintmax_t program_bytes() const { return program_.line_end_byte.back(); }
  std::size_t program_lines() const { return program_.line_end_byte.size() - 1; }

  std::uintmax_t random_byte(double from, double to) {
    std::uniform_real_distribution<double> d(from, to);
    return static_cast<std::uintmax_t>(d(rng_) * double(program_bytes()));
  }
  std::size_t random_block() {
    std::uniform_int_distribution<std::size_t> d(12, program_lines() - 3);
    return d(rng_);
  }

  void fail(const std::string& why) {
    if (result_.why.empty()) result_.why = why;
  }

  // A streamer's or resume's exit: 0 done and 1 interrupted are answers; `ours` is the signal we sent.
  void judge_exit(const std::string& who, int status, int ours, const fs::path& err) {
    if (status == 0 || status == 1 || (ours && status == 128 + ours)) return;
    std::ifstream in(err);
    std::string line, last;
    while (std::getline(in, line))
      if (!line.empty()) last = line;
    if (status < 0) {
      result_.hang = true;
      fail(who + " did not end in time");
    } else if (status >= 128) {
      result_.crash = true;
      fail(who + " died of signal " + std::to_string(status - 128) + ": " + last);
    } else {
      result_.crash = status != 2;
      fail(who + " exit " + std::to_string(status) + ": " + last);
    }
  }

  double send_timeout_s() const {
    return 10.0 * double(program_bytes()) / bench_.baud * 3 + bench_.data_timeout_s * 3 + 20;
  }
  double sim_timeout_s() const { return bench_.data_timeout_s * 2 + 5; }

  std::string journal_arg() const { return "--journal=" + journal_.string(); }

  std::vector<std::string> stream_args(const std::string& device) const {
    std::vector<std::string> args = {"stream",         program_.path.string(),
                                     "--journal",      journal_.string(),
                                     "--port",         device,
                                     "--baud",         std::to_string(bench_.baud),
                                     "--progress",     "none",
                                     "--profile",      bench_.machine_profile.string(),
                                     "--port-profile", bench_.port_profile.string()};
    if (result_.kind == FaultKind::Noise) args.insert(args.end(), {"--parity", "even"});
    return args;
  }

  // Waits until the streamer has journalled `bytes` (or ended first: then there is nothing to interrupt).
  bool reached(ChildProcess& streamer, std::uintmax_t bytes) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(send_timeout_s());
    while (std::chrono::steady_clock::now() < deadline) {
      const auto progress = last_progress(journal_);
      if (progress && progress->written_bytes >= bytes) return true;
      if (streamer.wait(0) >= 0) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    return false;
  }

  // STEP 1: the first send, with the run's fault.
  void first_send() {
    std::vector<std::string> sim_faults;
    const FaultKind kind = result_.kind;
    std::uintmax_t at_byte = 0;
    std::string fault;
    if (kind == FaultKind::LineCut || kind == FaultKind::TwoFaults) {
      fault = "drop-at-byte=" + std::to_string(random_byte(0.05, 0.95));
      sim_faults.push_back(fault);
    } else if (kind == FaultKind::Reset) {
      fault = "reset-at-block=" + std::to_string(random_block());
      sim_faults.push_back(fault);
    } else if (kind == FaultKind::PowerOff) {
      fault = "power-off-at-block=" + std::to_string(random_block());
      sim_faults.push_back(fault);
    } else if (kind == FaultKind::Noise) {
      std::uniform_real_distribution<double> spread(0.2, 1.5);
      const double p = 1.0 / (spread(rng_) * double(program_bytes()));
      fault = "noise=" + std::to_string(p) + "@seed=" + std::to_string(rng_() % 1000000 + 1);
      sim_faults.push_back(fault);
    } else if (kind != FaultKind::JournalFull) {
      at_byte = random_byte(0.05, 0.95);
    }
    Sim sim = start_sim(bench_, dir_, 1, sim_faults, "", kind == FaultKind::Noise);
    const fs::path err = dir_ / "stream.err";
    std::unique_ptr<ChildProcess> streamer;
    if (kind == FaultKind::JournalFull) {
      std::uniform_int_distribution<std::uintmax_t> limit(1024, std::max<std::uintmax_t>(2048, program_.journal_bytes));
      const std::uintmax_t fsize = limit(rng_);
      fault = "journal file size limit " + std::to_string(fsize) + " bytes";
      std::vector<std::string> args = {"--fsize=" + std::to_string(fsize), ChildProcess::self_binary()};
      for (auto& a : stream_args(sim.device)) args.push_back(a);
      streamer = std::make_unique<ChildProcess>(kPrlimit, args, err.string());
    } else {
      streamer = std::make_unique<ChildProcess>(ChildProcess::self_binary(), stream_args(sim.device), err.string());
    }
    int ours = 0;
    if (at_byte > 0) {
      const bool stop = kind == FaultKind::Stop;
      fault = std::string(stop ? "SIGSTOP" : "SIGKILL") + " after " + std::to_string(at_byte) + " bytes" +
              (kind == FaultKind::TruncatedJournal ? ", journal cut in its last record" : "");
      if (reached(*streamer, at_byte)) {
        // At a random moment after that byte, not just after a record was written.
        std::uniform_real_distribution<double> later_s(0, 0.3);
        std::this_thread::sleep_for(std::chrono::duration<double>(later_s(rng_)));
        if (stop) {
          streamer->signal(SIGSTOP);
          std::this_thread::sleep_for(std::chrono::duration<double>(bench_.data_timeout_s * 1.5 + 0.5));
          streamer->signal(SIGCONT);
        } else {
          streamer->signal(SIGKILL);
          ours = SIGKILL;
        }
      }
    }
    result_.fault = fault;
    const int status = streamer->wait(send_timeout_s());
    if (status < 0) streamer->signal(SIGKILL), streamer->wait(10);
    judge_exit("stream", status, ours, err);
    end_ = finish_sim(sim, sim_timeout_s());
    sends_.push_back({read_trace_rows(sim.trace.string()), 1, 0, {}});
    result_.sends = 1;
  }

  // STEP 3: resume on a fresh control standing where the tool stopped, as a user would: when the journal
  // says the send was interrupted, or it says completed but the control did not reach the program's end
  // (a reset or an alarm after the last byte: `resume --unfinished`).
  void resumes() {
    for (int i = 0; i < kMaxResumes && !end_.program_ended && result_.why.empty(); ++i) {
      const bool unfinished = journal_completed(journal_);
      dnc::ResumeRequest request;
      request.journal = journal_;
      request.unfinished = unfinished;
      request.machine = common::load_machine_profile(bench_.machine_profile);
      request.port = common::load_port_profile(bench_.port_profile);
      const dnc::ResumePlan plan = dnc::plan_resume(request);  // what the resume below will send
      std::vector<std::string> sim_faults;
      if (result_.kind == FaultKind::TwoFaults && i == 0) {
        const std::uintmax_t left = program_bytes() - plan.restart.restart_offset;
        std::uniform_int_distribution<std::uintmax_t> at(100, std::max<std::uintmax_t>(200, left * 9 / 10));
        const std::string second = "drop-at-byte=" + std::to_string(at(rng_));
        sim_faults.push_back(second);
        result_.fault += ", then " + second + " during the resume";
      }
      const int index = static_cast<int>(sends_.size()) + 1;
      Sim sim = start_sim(bench_, dir_, index, sim_faults, end_.stop, result_.kind == FaultKind::Noise);
      const fs::path err = dir_ / ("resume-" + std::to_string(index) + ".err");
      std::vector<std::string> args = {"resume",         journal_arg(),
                                       "--port",         sim.device,
                                       "--progress",     "none",
                                       "--profile",      bench_.machine_profile.string(),
                                       "--port-profile", bench_.port_profile.string()};
      if (unfinished) args.push_back("--unfinished");
      ChildProcess resume(ChildProcess::self_binary(), args, err.string());
      const int status = resume.wait(send_timeout_s());
      if (status < 0) resume.signal(SIGKILL), resume.wait(10);
      judge_exit("resume", status, 0, err);
      const std::string start = end_.stop;
      end_ = finish_sim(sim, sim_timeout_s());
      sends_.push_back({read_trace_rows(sim.trace.string()), plan.restart.restart_line,
                        plan.stream.resume ? plan.stream.resume->preamble.size() : 0, parse_point(start)});
      ++result_.sends;
    }
  }

  // STEP 4: what the controllers executed against the uninterrupted run.
  void judge() {
    FaultJudgeInput in;
    in.reference = program_.reference;
    in.sends = sends_;
    in.line_end_byte = program_.line_end_byte;
    // A journal cut inside its last record has lost that record: the restart may lie one record earlier.
    in.overlap_bytes = bench_.overlap_bytes + (result_.kind == FaultKind::TruncatedJournal ? bench_.record_bytes : 0);
    in.safe_z_mm = program_.safe_z_mm;
    in.all_axes_from_line = program_.all_axes_from_line;
    result_.verdict = judge_fault_run(in);
    if (!result_.completed) fail("the job did not complete after " + std::to_string(result_.sends) + " sends");
    fail(result_.verdict.why);
  }

  const FaultBench& bench_;
  const FaultProgram& program_;
  fs::path dir_;
  std::mt19937_64 rng_;
  fs::path journal_;
  SimEnd end_;  // how the control of the last send ended
  std::vector<ExecutedSend> sends_;
  FaultRunResult result_;
};

}  // namespace

const std::vector<FaultKind>& all_fault_kinds() {
  static const std::vector<FaultKind> kinds = [] {
    std::vector<FaultKind> k;
    for (const auto& kn : kKinds) k.push_back(kn.kind);
    return k;
  }();
  return kinds;
}

std::string to_string(FaultKind kind) {
  for (const auto& kn : kKinds)
    if (kn.kind == kind) return kn.name;
  return "?";
}

std::vector<FaultKind> parse_fault_kinds(const std::string& list) {
  if (list == "all") return all_fault_kinds();
  std::vector<FaultKind> kinds;
  std::istringstream in(list);
  std::string name;
  while (std::getline(in, name, ',')) {
    bool found = false;
    for (const auto& kn : kKinds)
      if (name == kn.name) kinds.push_back(kn.kind), found = true;
    if (!found) {
      std::string names;
      for (const auto& kn : kKinds) names += std::string(names.empty() ? "" : ", ") + kn.name;
      throw common::InputError("--kinds: no fault kind '" + name + "' (all, or a comma list of: " + names + ")");
    }
  }
  if (kinds.empty()) throw common::InputError("--kinds: empty list");
  return kinds;
}

FaultProgram prepare_fault_program(const FaultBench& bench, const fs::path& path, const fs::path& dir) {
  FaultProgram p;
  p.path = path;
  std::ifstream in(path, std::ios::binary);
  std::string line;
  p.line_end_byte.push_back(0);
  bool x = false, y = false, z = false;
  while (std::getline(in, line)) {
    p.line_end_byte.push_back(p.line_end_byte.back() + line.size() + 1);
    const engine::ParseResult parsed = engine::parse_block(line, p.line_end_byte.size() - 1, engine::DialectLimits{});
    if (parsed.ok()) {
      x = x || parsed.block().x, y = y || parsed.block().y, z = z || parsed.block().z;
      if (!(x && y && z)) p.all_axes_from_line = p.line_end_byte.size();
    }
  }
  fs::create_directories(dir);
  const fs::path journal = dir / "reference.journal";
  fs::remove(journal);
  Sim sim = start_sim(bench, dir, 0, {}, "", false);
  ChildProcess streamer(ChildProcess::self_binary(),
                        {"stream", path.string(), "--journal", journal.string(), "--port", sim.device, "--baud",
                         std::to_string(bench.baud), "--progress", "none", "--profile", bench.machine_profile.string(),
                         "--port-profile", bench.port_profile.string()},
                        (dir / "reference.err").string());
  const int status = streamer.wait(10.0 * double(p.line_end_byte.back()) / bench.baud * 3 + 30);
  finish_sim(sim, bench.data_timeout_s * 2 + 5);
  if (status != 0)
    throw common::RuntimeError("bench faults: " + path.string() + " did not stream without a fault (exit " +
                               std::to_string(status) + ", see " + (dir / "reference.err").string() + ")");
  p.reference = read_trace_rows(sim.trace.string());
  p.journal_bytes = fs::file_size(journal);
  // The re-entry retracts to the profile's safe height or the program's own highest Z, when higher.
  const common::MachineProfile machine = common::load_machine_profile(bench.machine_profile);
  engine::ScanOptions options;
  options.limits = engine::dialect_limits_for(machine);
  options.safe_z_mm = machine.safe_z_mm;
  const double highest = engine::scan_file_to_block(path, engine::BlockTarget::line(-1), options).highest_tip_z_mm;
  p.safe_z_mm = std::max(machine.safe_z_mm, highest);
  return p;
}

FaultRunResult run_fault(const FaultBench& bench, const FaultProgram& program, FaultKind kind, std::uint64_t seed,
                         const fs::path& dir) {
  return FaultRunner(bench, program, kind, seed, dir).run();
}

nlohmann::ordered_json FaultRunResult::to_json() const {
  nlohmann::ordered_json j;
  j["kind"] = to_string(kind);
  j["seed"] = seed;
  j["program"] = program;
  j["fault"] = fault;
  j["sends"] = sends;
  j["completed"] = completed;
  j["blocks_lost"] = verdict.blocks_lost;
  j["blocks_repeated_outside_overlap"] = verdict.blocks_repeated_outside_overlap;
  j["blocks_corrupted"] = verdict.blocks_corrupted;
  j["unsafe_reentries"] = verdict.unsafe_reentries;
  j["overlap_bytes_max"] = verdict.overlap_bytes_max;
  j["hang"] = hang;
  j["crash"] = crash;
  if (!why.empty()) j["why"] = why;
  return j;
}

}  // namespace app
