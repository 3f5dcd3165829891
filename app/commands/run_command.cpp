// `spiraldnc run MESH --port DEV [plan options] [port options]`: plan in-process, write the program and
// the journal side by side, then drip-feed the program with the streamer (the same code path as
// `stream`: progress, faults, journal). `spiraldnc resume --journal J` works on its journal like any other.
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "app/commands/command_table.h"
#include "app/commands/stream_options.h"
#include "app/jobs/stream_outcome.h"
#include "app/jobs/plan_job.h"
#include "common/error.h"
#include "dnc/stream/stream_request.h"

namespace app {
namespace {

struct RunArgs {
  PlanJobArgs plan;
  std::string device;
  StreamCliOptions stream;
};

int run_job(RunArgs a) {
  if (a.plan.output.empty()) a.plan.output = std::filesystem::path(a.plan.mesh).stem().string() + ".mpf";
  a.plan.baud = a.stream.baud;  // the line-rate warning is judged at the rate the job streams at
  const PlanJobResult plan = run_plan_job(a.plan);
  std::cout << plan_summary_line(plan.summary) << "\n";

  dnc::StreamRequest request;
  request.program = a.plan.output;
  request.device = a.device;
  request.port = with_line_settings(plan.port, a.stream);  // plan checked --baud is a standard rate
  request.machine = plan.machine;
  request.journal = a.stream.journal;
  apply_job_options(a.stream, request);
  const dnc::StreamOutcome outcome = dnc::run_stream(request);
  return report_stream_outcome(outcome);
}

}  // namespace

void add_run_command(CLI::App& root, CommandTable& table) {
  auto a = std::make_shared<RunArgs>();
  CLI::App* c = root.add_subcommand("run", "Plan a mesh and stream the program straight to the mill");
  c->add_option("mesh", a->plan.mesh, "Design mesh (.stl .obj .ply .off), mm, faces towards +Z")->required();
  c->add_option("--port", a->device, "Serial device of the control, e.g. /dev/ttyUSB0")->required();
  c->add_option("-o,--output", a->plan.output, "Program to write (default: <mesh stem>.mpf here)");
  c->add_option("--report", a->plan.report, "Plan report JSON to write");
  add_plan_options(*c, a->plan, false);
  c->get_option("--scallop")->required();
  add_stream_cli_options(*c, a->stream, true, true);
  table.push_back({c, [a]() { return run_job(*a); }});
}

}  // namespace app
