// `spiraldnc sim`: an 802D-class controller simulator on a pseudo-tty (docs/simulator.md).
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/commands/command_table.h"
#include "common/error.h"
#include "common/profile_locator.h"
#include "simulator/session/send_session.h"
#include "simulator/session/sim_session.h"

namespace app {
namespace {

struct SimArgs {
  std::string profile = "siemens-802d";
  std::string port_profile = "802d-default";
  std::string link, listen, trace, receive_to, report, control, mode = "execute", program;
  std::optional<int> baud;  // unset: the port profile's
  bool any_baud = false;    // --any-baud: no 802D rate check (benchmarks of the simulator)
  double override_pct = 100;
  double speed = 1;
  bool once = false;
  std::vector<std::string> faults;
  std::string start;  // "X,Y,Z"
};

// "--start X,Y,Z": where the tool tip stands at power on (the dry run resumes where the last send stopped).
engine::Vec3 parse_start(const std::string& text) {
  double v[3];
  char tail = 0;
  if (std::sscanf(text.c_str(), "%lf,%lf,%lf%c", &v[0], &v[1], &v[2], &tail) != 3 || !std::isfinite(v[0]) ||
      !std::isfinite(v[1]) || !std::isfinite(v[2]))
    throw common::InputError("--start '" + text + "': expected X,Y,Z in mm");
  return {v[0], v[1], v[2]};
}

std::optional<std::filesystem::path> path_or_none(const std::string& s) {
  if (s.empty()) return std::nullopt;
  return std::filesystem::path(s);
}

// --mode send: the control sends its stored program, as the operator's "send" softkey would.
int run_send(const SimArgs& a, const common::PortProfile& port, int baud) {
  if (a.program.empty()) throw common::InputError("--mode send needs --program FILE");
  simulator::SendOptions o;
  o.port = port;
  o.baud = baud;
  o.program = a.program;
  o.link = path_or_none(a.link);
  return simulator::run_send_session(o, std::cout).exit_code;
}

int run_sim(const SimArgs& a) {
  simulator::SessionOptions o;
  o.machine = common::load_machine_profile(common::locate_profile(common::ProfileKind::Machine, a.profile));
  o.port = common::load_port_profile(common::locate_profile(common::ProfileKind::Port, a.port_profile));
  o.baud = a.baud.value_or(o.port.baud);
  // The 802D's V24 interface offers the standard rates up to 115200: any other is refused, as its dialog does.
  if (o.baud <= 0 || (!a.any_baud && (!common::is_standard_baud(o.baud) || o.baud < 300 || o.baud > 115200)))
    throw common::InputError("--baud " + std::to_string(o.baud) +
                             ": the 802D offers 300, 600, 1200, 2400, 4800, 9600, 19200, 38400, 57600 or 115200");
  if (a.mode == "send") {
    if (!a.listen.empty()) throw common::InputError("--listen works with --mode execute or receive");
    return run_send(a, o.port, o.baud);
  }
  if (!a.program.empty()) throw common::InputError("--program needs --mode send");
  if (!(a.speed > 0) || a.speed > 1e9)
    throw common::InputError("--speed " + std::to_string(a.speed) + ": must be in (0, 1e9]");
  o.speed = a.speed;
  o.override_pct = a.override_pct;
  if (!a.start.empty()) o.start_tip_mm = parse_start(a.start);
  o.mode = a.mode == "receive" ? simulator::SimMode::Receive : simulator::SimMode::Execute;
  o.faults = simulator::parse_faults(a.faults);
  o.link = path_or_none(a.link);
  if (!a.listen.empty()) o.listen = a.listen;
  o.trace = path_or_none(a.trace);
  o.receive_to = path_or_none(a.receive_to);
  o.report = path_or_none(a.report);
  o.control = path_or_none(a.control);
  o.once = a.once;
  if (o.receive_to && o.mode != simulator::SimMode::Receive)
    throw common::InputError("--receive-to needs --mode receive");
  return simulator::run_sim_session(o, std::cout).exit_code;
}

}  // namespace

void add_sim_command(CLI::App& root, CommandTable& table) {
  CLI::App* sub = root.add_subcommand("sim", "Run an 802D-class controller simulator on a pseudo-tty");
  auto args = std::make_shared<SimArgs>();
  sub->add_option("--profile", args->profile, "Machine profile NAME|PATH (travel, rapid, reload buffer)");
  sub->add_option("--port-profile", args->port_profile, "Port profile NAME|PATH (framing, XON/XOFF, EOT)");
  sub->add_option("--link", args->link, "Also make a symlink PATH to the pty slave (removed on exit)");
  sub->add_option("--listen", args->listen,
                  "Listen on HOST:PORT (PORT 0: any free one) as a serial device server's raw TCP port, not a pty");
  sub->add_option("--baud", args->baud,
                  "Line rate of the wire model, a rate the 802D offers: 300 .. 115200 (default: the port profile's)");
  sub->add_option("--speed", args->speed, "Run execution K times faster than real time");
  sub->add_flag("--any-baud", args->any_baud,
                "Accept a --baud no 802D offers (above 0): measures the simulator itself beyond any real line");
  sub->add_option("--override", args->override_pct,
                  "Feed override switch at power on, 0-120 % (the control socket turns it while running)")
      ->check(CLI::Range(0.0, 120.0));
  sub->add_option("--mode", args->mode,
                  "execute (Execute from external), receive (program input) or send (program output of --program)")
      ->check(CLI::IsMember({"execute", "receive", "send"}));
  sub->add_option("--program", args->program, "Send mode: the stored program the control sends")
      ->check(CLI::ExistingFile);
  sub->add_option("--trace", args->trace, "CSV of executed motion blocks: block,x,y,z,feed_mm_min");
  sub->add_option("--receive-to", args->receive_to, "Receive mode: store the program here");
  sub->add_option("--report", args->report, "JSON report of the HMI state at exit");
  sub->add_option("--start", args->start, "Tool tip X,Y,Z (mm) at power on (default 0,0,0)");
  sub->add_flag("--once", args->once, "Exit after the program ends, an alarm, a reset or power off");
  sub->add_option("--control", args->control, "Unix socket answering one JSON line per request (state, report)");
  sub->add_option("--fault", args->faults,
                  "drop-at-byte=N | reset-at-block=N | noise=P[@seed=S] | hold-xoff-ms=T@block=N | "
                  "power-off-at-block=N (repeatable)");
  table.push_back({sub, [args]() { return run_sim(*args); }});
}

}  // namespace app
