#include "app/jobs/dryrun_job.h"

#include <csignal>
#include <chrono>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "common/child_process.h"
#include "app/jobs/dryrun_summary.h"
#include "app/jobs/simulator_launch.h"
#include "app/jobs/trace_join.h"
#include "common/atomic_file.h"
#include "common/error.h"
#include "common/profile_locator.h"
#include "dnc/resume/resume_job.h"
#include "dnc/stream/stream_request.h"
#include "engine/verify/error_map_png.h"
#include "engine/verify/trace_csv.h"
#include "engine/verify/verify_run.h"
#include "spdlog/spdlog.h"

namespace app {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr int kDefaultDryrunBaud = 57600;
constexpr double kSimulatorStartTimeoutS = 20;
constexpr double kSimulatorExitTimeoutS = 120;
constexpr double kInterruptedExitWaitS = 3;

using SimulatorRun = SendRecord;

// Starts a simulator, hands its port to `send`, waits for it to finish and reads its report.
template <typename Send>
SimulatorRun run_against_simulator(const DryrunArgs& a, const common::PortProfile& port, int index,
                                   const std::vector<std::string>& faults, const std::string& start, Send send) {
  SimulatorRun run;
  run.trace = fs::path(a.out_dir) / ("trace-" + std::to_string(index) + ".csv");
  run.report = fs::path(a.out_dir) / ("sim-" + std::to_string(index) + ".json");
  SimulatorLaunch launch;
  launch.speed = a.speed;
  launch.baud = port.baud;
  launch.machine_profile = a.plan.profile;
  launch.port_profile = a.plan.port;
  launch.trace = run.trace;
  launch.report = run.report;
  launch.faults = faults;
  launch.start = start;
  RunningSimulator running = start_simulator(launch, kSimulatorStartTimeoutS);
  common::ChildProcess& sim = *running.process;
  run.outcome = send(running.device);
  // A completed send still has the control's buffer to execute; an interrupted one left a control that has
  // nothing more to do, so it is told to write its report and stop (the report is written on SIGTERM too).
  const bool completed = run.outcome.status == dnc::StreamStatus::Completed;
  if (sim.wait(completed ? kSimulatorExitTimeoutS : kInterruptedExitWaitS) < 0) {
    sim.signal(SIGTERM);  // the program ended or the line died; the report is written on SIGTERM too
    sim.wait(10);
  }
  std::ifstream in(run.report);
  if (!in) throw common::RuntimeError(run.report.string() + ": the simulator wrote no report");
  run.state = json::parse(in, nullptr, false);
  if (run.state.is_discarded()) throw common::RuntimeError(run.report.string() + ": unreadable simulator report");
  return run;
}

common::PortProfile dryrun_port(const DryrunArgs& a) {
  common::PortProfile port = common::load_port_profile(common::locate_profile(common::ProfileKind::Port, a.plan.port));
  port.baud = a.baud.value_or(kDefaultDryrunBaud);
  if (!common::is_standard_baud(port.baud))
    throw common::InputError("--baud " + std::to_string(port.baud) + ": not a standard rate");
  return port;
}

// STEP 1: plan into DIR/program.mpf; the old job files of DIR go first so no stale journal is resumed.
PlanJobResult plan_step(DryrunArgs& a) {
  if (a.plan.mesh.empty()) a.plan.mesh = (common::data_dir() / "sample-part.stl").string();
  if (a.plan.scallop_mm == 0) a.plan.scallop_mm = 0.05;
  if (!(a.speed > 0)) throw common::InputError("--speed must be > 0");
  fs::create_directories(a.out_dir);
  for (const char* stale : {"program.mpf", "program.mpf.journal", "job.journal", "trace.csv"})
    fs::remove(fs::path(a.out_dir) / stale);
  a.plan.output = (fs::path(a.out_dir) / "program.mpf").string();
  a.plan.report = (fs::path(a.out_dir) / "plan.json").string();
  return run_plan_job(a.plan);
}

// STEP 2: the first send, with the faults asked for.
SimulatorRun stream_step(const DryrunArgs& a, const PlanJobResult& plan, const common::PortProfile& port) {
  return run_against_simulator(a, port, 1, a.faults, "", [&](const std::string& device) {
    dnc::StreamRequest request;
    request.program = a.plan.output;
    request.device = device;
    request.port = port;
    request.machine = plan.machine;
    request.journal = fs::path(a.out_dir) / "job.journal";
    request.progress = dnc::ProgressStyle::Lines;
    return dnc::run_stream(request);
  });
}

std::string position_arg(const json& state) {
  const json& p = state.at("position_mm");
  std::ostringstream s;
  s << p.at("x").get<double>() << "," << p.at("y").get<double>() << "," << p.at("z").get<double>();
  return s.str();
}

// STEP 3: resume from the journal on a fresh simulator that starts where the tool stopped.
std::vector<SimulatorRun> resume_steps(const DryrunArgs& a, const PlanJobResult& plan, const common::PortProfile& port,
                                       std::vector<SimulatorRun> runs) {
  while (runs.back().outcome.status != dnc::StreamStatus::Completed) {
    const auto status = runs.back().outcome.status;
    if (status == dnc::StreamStatus::Rejected) throw common::InputError(runs.back().outcome.reason);
    if (static_cast<int>(runs.size()) > a.max_resumes)
      throw common::RuntimeError("dry run: still interrupted after " + std::to_string(a.max_resumes) + " resumes");
    spdlog::info("dryrun: send {} ended: {}; resuming from the journal", runs.size(), runs.back().outcome.reason);
    const std::string start = position_arg(runs.back().state);
    runs.push_back(
        run_against_simulator(a, port, static_cast<int>(runs.size()) + 1, {}, start, [&](const std::string& device) {
          dnc::ResumeRequest request;
          request.journal = fs::path(a.out_dir) / "job.journal";
          request.device = device;
          request.port = port;
          request.machine = plan.machine;
          request.progress = dnc::ProgressStyle::Lines;
          return dnc::run_resume(request);
        }));
  }
  return runs;
}

// STEP 4: verify what the simulators executed.
engine::VerifyResult verify_step(const DryrunArgs& a, const PlanJobResult& plan,
                                 const std::vector<SimulatorRun>& runs) {
  std::vector<fs::path> traces;
  for (const auto& r : runs) traces.push_back(r.trace);
  const fs::path joined = fs::path(a.out_dir) / "trace.csv";
  join_traces(traces, joined);
  engine::VerifyRequest request;
  request.radius_mm = plan.radius_mm;
  request.allowance_mm = a.allowance_mm.value_or(a.plan.scallop_mm);
  request.gouge_tolerance_mm = plan.machine.gouge_tolerance_mm;
  request.grid_mm = a.grid_mm;
  if (a.plan.stock_mm) request.stock_mm = *a.plan.stock_mm;  // the Z-map's stock is the one the plan assumed
  engine::VerifyResult result = engine::verify_moves(
      plan.design.mesh, request, [&](engine::MoveSink& sink) { engine::read_trace_csv(joined, sink); });
  engine::write_error_map_png(fs::path(a.out_dir) / "errormap.png", result.machined, result.error_mm, result.stats,
                              "dry run: " + fs::path(a.plan.mesh).filename().string());
  return result;
}

}  // namespace

void add_dryrun_options(CLI::App& c, DryrunArgs& a) {
  c.add_option("mesh", a.plan.mesh, "Design mesh (default: the bundled sample data/sample-part.stl)");
  add_plan_options(c, a.plan, false);
  c.add_option("--baud", a.baud, "Line rate of the simulated link (default 57600)");
  c.add_option("--speed", a.speed, "Simulated execution K times faster than real time")->capture_default_str();
  c.add_option("--fault", a.faults, "Simulator fault for the first send (drop-at-byte=N, reset-at-block=N, ...)");
  c.add_option("--out", a.out_dir, "Folder for program, journal, traces, reports, error map")->capture_default_str();
  c.add_option("--allowance", a.allowance_mm, "Allowed under-cut in mm (default: the scallop height)");
  c.add_option("--grid", a.grid_mm, "Z-map cell size in mm (default: part size / 1000)");
}

int run_dryrun(const DryrunArgs& args) {
  DryrunArgs a = args;
  const common::PortProfile port = dryrun_port(a);
  a.plan.baud = port.baud;  // the plan's line-rate warning judges the rate of this dry run, not the profile's
  const PlanJobResult plan = plan_step(a);
  std::vector<SimulatorRun> runs = resume_steps(a, plan, port, {stream_step(a, plan, port)});
  const engine::VerifyResult verified = verify_step(a, plan, runs);
  StreamTotals totals = stream_totals(runs, port);
  totals.machine = machine_starvation(a.plan.output, plan.machine, port);
  return print_dryrun_summary(a.out_dir, a.plan.mesh, plan, port, totals, verified, a.speed);
}

}  // namespace app
