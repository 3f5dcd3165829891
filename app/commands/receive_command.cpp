// `spiraldnc receive --port DEV -o FILE`: store a program the control sends (dnc::receive_program).
#include <iostream>

#include "app/commands/command_table.h"
#include "app/commands/stream_options.h"
#include "common/error.h"
#include "common/machine_profile.h"
#include "common/port_profile.h"
#include "common/profile_locator.h"
#include "dnc/receive/receive_job.h"
#include "engine/gcode/number_format.h"

namespace app {
namespace {

struct ReceiveOptions {
  std::string device;
  std::string output;
  std::string machine = "siemens-802d";
  std::string port_profile = "802d-default";
  double timeout_s = 5;
  double wait_s = 0;
  StreamCliOptions line;
};

int run(const ReceiveOptions& o) {
  dnc::ReceiveRequest request;
  request.device = o.device;
  request.output = o.output;
  request.port = with_line_settings(
      common::load_port_profile(common::locate_profile(common::ProfileKind::Port, o.port_profile)), o.line);
  request.limits = engine::dialect_limits_for(
      common::load_machine_profile(common::locate_profile(common::ProfileKind::Machine, o.machine)));
  request.idle_timeout_s = o.timeout_s;
  request.wait_s = o.wait_s;
  std::cerr << "receive: waiting on " << o.device << " for the control to send\n";
  const dnc::ReceiveResult r = dnc::receive_program(request);
  using engine::format_decimal;
  std::cout << "received " << (r.program_name.empty() ? std::string("a program") : r.program_name)
            << (r.programs > 1 ? " and " + std::to_string(r.programs - 1) + " more" : std::string()) << ": " << r.lines
            << " lines, " << r.program_bytes << " bytes to " << o.output << "; " << r.wire_bytes
            << " bytes on the line in " << format_decimal(r.seconds, 1) << " s ("
            << format_decimal(100 * r.line_fraction, 1) << " % of the line rate), ended by "
            << (r.ended_by_eot ? "the end-of-transmission character" : "the idle timeout") << ", " << r.xoff_sent
            << " XOFF\n";
  for (const auto& e : r.errors) std::cerr << o.output << ":" << e.message() << "\n";
  if (!r.errors.empty()) {
    std::cerr << "spiraldnc: " << o.output << ": stored, but " << r.errors.size()
              << (r.errors.size() == 1 ? " block the control's dialect refuses\n"
                                       : " blocks the control's dialect refuses\n");
    return common::kExitInput;
  }
  return 0;
}

}  // namespace

void add_receive_command(CLI::App& root, CommandTable& table) {
  auto o = std::make_shared<ReceiveOptions>();
  CLI::App* sub = root.add_subcommand("receive", "Store a program the control sends (program output over V24)");
  sub->add_option("--port", o->device, "Serial device, e.g. /dev/ttyUSB0")->required();
  sub->add_option("-o,--output", o->output, "Program file to write (atomically)")->required();
  sub->add_option("--profile", o->machine, "Machine profile NAME|PATH (block and name limits of the check)");
  sub->add_option("--port-profile", o->port_profile, "Port profile NAME|PATH (line settings, EOT character)");
  sub->add_option("--timeout", o->timeout_s, "Seconds without a byte that end the transfer once it began")
      ->check(CLI::Range(0.1, 3600.0));
  sub->add_option("--wait", o->wait_s, "Seconds to wait for the first byte (0: until interrupted)")
      ->check(CLI::Range(0.0, 86400.0));
  add_line_cli_options(*sub, o->line);
  table.push_back({sub, [o]() { return run(*o); }});
}

}  // namespace app
