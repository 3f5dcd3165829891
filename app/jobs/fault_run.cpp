#include "app/jobs/fault_run.h"

#include <chrono>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <memory>
#include <random>
#include <thread>

#include "app/jobs/fault_sim.h"
#include "common/child_process.h"
#include "common/machine_profile.h"
#include "common/port_profile.h"
#include "dnc/journal/journal_reader.h"
#include "dnc/resume/resume_job.h"

namespace app {
namespace {

namespace fs = std::filesystem;
using common::ChildProcess;

constexpr int kMaxResumes = 3;
constexpr const char* kPrlimit = "/usr/bin/prlimit";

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
      // Done when the last control ran the program to M30 (a streamer killed after its last byte leaves a
      // journal without its end record, and nothing to resume).
      result_.completed = end_.program_ended;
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

  // The first send's fault: a simulator fault, or a byte at which the streamer is signalled, or a file
  // size limit under which it runs.
  struct FirstFault {
    std::vector<std::string> sim_faults;
    std::uintmax_t signal_at_byte = 0;
    std::uintmax_t file_size_limit = 0;
  };

  FirstFault choose_fault() {
    FirstFault f;
    switch (result_.kind) {
      case FaultKind::LineCut:
      case FaultKind::TwoFaults:
        f.sim_faults.push_back("drop-at-byte=" + std::to_string(random_byte(0.05, 0.95)));
        break;
      case FaultKind::Reset:
        f.sim_faults.push_back("reset-at-block=" + std::to_string(random_block()));
        break;
      case FaultKind::PowerOff:
        f.sim_faults.push_back("power-off-at-block=" + std::to_string(random_block()));
        break;
      case FaultKind::Noise: {
        std::uniform_real_distribution<double> spread(0.2, 1.5);  // about one error per 0.2-1.5 programs
        const double p = 1.0 / (spread(rng_) * double(program_bytes()));
        f.sim_faults.push_back("noise=" + std::to_string(p) + "@seed=" + std::to_string(rng_() % 1000000 + 1));
        break;
      }
      case FaultKind::JournalFull: {
        std::uniform_int_distribution<std::uintmax_t> limit(1024,
                                                            std::max<std::uintmax_t>(2048, program_.journal_bytes));
        f.file_size_limit = limit(rng_);
        result_.fault = "journal file size limit " + std::to_string(f.file_size_limit) + " bytes";
        break;
      }
      case FaultKind::Kill:
      case FaultKind::Stop:
      case FaultKind::TruncatedJournal:
        f.signal_at_byte = random_byte(0.05, 0.8);  // and a moment later (signal_streamer): still mid-program
        result_.fault = std::string(result_.kind == FaultKind::Stop ? "SIGSTOP" : "SIGKILL") + " after " +
                        std::to_string(f.signal_at_byte) + " bytes" +
                        (result_.kind == FaultKind::TruncatedJournal ? ", journal cut in its last record" : "");
        break;
    }
    if (!f.sim_faults.empty()) result_.fault = f.sim_faults.front();
    return f;
  }

  std::unique_ptr<ChildProcess> start_streamer(const std::string& device, std::uintmax_t file_size_limit) {
    const std::string err = (dir_ / "stream.err").string();
    if (!file_size_limit) return std::make_unique<ChildProcess>(ChildProcess::self_binary(), stream_args(device), err);
    std::vector<std::string> args = {"--fsize=" + std::to_string(file_size_limit), ChildProcess::self_binary()};
    for (auto& a : stream_args(device)) args.push_back(a);
    return std::make_unique<ChildProcess>(kPrlimit, args, err);
  }

  // Signals the streamer at a random moment after it has journalled `at_byte`: within one and a half record
  // intervals of the line, so not just after a record. Returns the signal it will have died of (0: none).
  int signal_streamer(ChildProcess& streamer, std::uintmax_t at_byte) {
    if (!at_byte || !reached(streamer, at_byte)) return 0;
    std::uniform_real_distribution<double> later_s(0, 1.5 * double(bench_.record_bytes) * 10 / bench_.baud);
    std::this_thread::sleep_for(std::chrono::duration<double>(later_s(rng_)));
    if (result_.kind != FaultKind::Stop) {
      streamer.signal(SIGKILL);
      return SIGKILL;
    }
    streamer.signal(SIGSTOP);  // past the control's data timeout: it alarms and ends the line
    std::this_thread::sleep_for(std::chrono::duration<double>(bench_.data_timeout_s * 1.5 + 0.5));
    streamer.signal(SIGCONT);
    return 0;
  }

  // STEP 1: the first send, with the run's fault.
  void first_send() {
    const FirstFault fault = choose_fault();
    Sim sim = start_sim(bench_, dir_, 1, fault.sim_faults, "", result_.kind == FaultKind::Noise);
    std::unique_ptr<ChildProcess> streamer = start_streamer(sim.device, fault.file_size_limit);
    const int ours = signal_streamer(*streamer, fault.signal_at_byte);
    const int status = streamer->wait(send_timeout_s());
    if (status < 0) streamer->signal(SIGKILL), streamer->wait(10);
    judge_exit("stream", status, ours, dir_ / "stream.err");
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
      std::vector<std::string> args = {"resume",
                                       "--journal",
                                       journal_.string(),
                                       "--port",
                                       sim.device,
                                       "--progress",
                                       "none",
                                       "--profile",
                                       bench_.machine_profile.string(),
                                       "--port-profile",
                                       bench_.port_profile.string()};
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
