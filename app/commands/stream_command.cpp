// `spiraldnc stream PROGRAM --port DEV ...`: drip-feed a program over a serial line (dnc::run_stream).
#include <iostream>

#include "app/commands/command_table.h"
#include "app/commands/stream_options.h"
#include "app/jobs/stream_outcome.h"
#include "common/error.h"
#include "common/machine_profile.h"
#include "common/port_profile.h"
#include "common/profile_locator.h"
#include "dnc/stream/stream_request.h"

namespace app {
namespace {

struct StreamOptions {
  std::string program;
  std::string device;
  std::string machine = "siemens-802d";
  std::string port_profile = "802d-default";
  StreamCliOptions stream;
};

int run(const StreamOptions& o) {
  dnc::StreamRequest request;
  request.program = o.program;
  request.device = o.device;
  request.port = with_line_settings(
      common::load_port_profile(common::locate_profile(common::ProfileKind::Port, o.port_profile)), o.stream);
  request.machine = common::load_machine_profile(common::locate_profile(common::ProfileKind::Machine, o.machine));
  request.journal = o.stream.journal;
  apply_job_options(o.stream, request);
  const dnc::StreamOutcome outcome = dnc::run_stream(request);
  return report_stream_outcome(outcome);
}

}  // namespace

void add_stream_command(CLI::App& root, CommandTable& table) {
  auto o = std::make_shared<StreamOptions>();
  CLI::App* sub = root.add_subcommand("stream", "Drip-feed a program to the control over a serial line");
  sub->add_option("PROGRAM", o->program, "Program file (802D dialect)")->required()->check(CLI::ExistingFile);
  sub->add_option("--port", o->device, "Serial device, e.g. /dev/ttyUSB0")->required();
  sub->add_option("--profile", o->machine, "Machine profile NAME|PATH (receive buffer, block checks)");
  sub->add_option("--port-profile", o->port_profile, "Port profile NAME|PATH (line settings, framing, timeouts)");
  add_stream_cli_options(*sub, o->stream, true, true);
  table.push_back({sub, [o]() { return run(*o); }});
}

}  // namespace app
