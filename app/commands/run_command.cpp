// `spiraldnc run MESH --port DEV [plan options] [port options]`: plan in-process, write the program, its
// sidecar and the journal side by side, then drip-feed the program with the streamer (the same code path as
// `stream`: progress, faults, journal). `spiraldnc resume --journal J` works on its journal like any other.
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "app/commands/command_table.h"
#include "app/jobs/stream_outcome.h"
#include "app/jobs/plan_job.h"
#include "common/error.h"
#include "dnc/stream/stream_request.h"

namespace app {
namespace {

struct RunArgs {
  PlanJobArgs plan;
  std::string device, journal, check = "strict";
  std::optional<int> baud;
  std::optional<std::string> handshake;
};

int run_job(RunArgs a) {
  if (a.plan.output.empty()) a.plan.output = std::filesystem::path(a.plan.mesh).stem().string() + ".mpf";
  a.plan.baud = a.baud;  // the line-rate warning is judged at the rate the job streams at
  const PlanJobResult plan = run_plan_job(a.plan);
  std::cout << plan_summary_line(plan.summary) << "\n";

  dnc::StreamRequest request;
  request.program = a.plan.output;
  request.device = a.device;
  request.port = plan.port;  // with --baud applied (run_plan_job checks it is a standard rate)
  if (a.handshake)
    request.port.handshake = *a.handshake == "rtscts" ? common::Handshake::RtsCts
                             : *a.handshake == "none" ? common::Handshake::None
                                                      : common::Handshake::XonXoff;
  request.machine = plan.machine;
  request.journal = a.journal;
  request.check = dnc::parse_check_mode(a.check);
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
  c->add_option("--journal", a->journal, "Journal file (default: PROGRAM.journal)");
  c->add_option("--baud", a->baud, "Baud rate (overrides the port profile)");
  c->add_option("--handshake", a->handshake, "xonxoff | rtscts | none (overrides the port profile)")
      ->check(CLI::IsMember({"xonxoff", "rtscts", "none"}));
  c->add_option("--check", a->check, "Check each block before sending: strict, warn, off")
      ->check(CLI::IsMember({"strict", "warn", "off"}));
  table.push_back({c, [a]() { return run_job(*a); }});
}

}  // namespace app
