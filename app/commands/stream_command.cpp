// `spiraldnc stream PROGRAM --port DEV ...`: drip-feed a program over a serial line (dnc::run_stream).
#include <iostream>

#include "app/commands/command_table.h"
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
  std::optional<int> baud;
  std::optional<int> data_bits;
  std::optional<std::string> parity;
  std::optional<int> stop_bits;
  std::optional<std::string> handshake;
  std::string journal;
  std::string check = "strict";
  std::string progress = "auto";
};

common::PortProfile port_profile(const StreamOptions& o) {
  common::PortProfile port = common::load_port_profile(common::locate_profile(common::ProfileKind::Port, o.port_profile));
  if (o.baud) {
    if (!common::is_standard_baud(*o.baud)) throw common::InputError("--baud " + std::to_string(*o.baud) + ": not a standard rate");
    port.baud = *o.baud;
  }
  if (o.data_bits) port.data_bits = *o.data_bits;
  if (o.stop_bits) port.stop_bits = *o.stop_bits;
  if (o.parity) port.parity = *o.parity == "even" ? common::Parity::Even : *o.parity == "odd" ? common::Parity::Odd : common::Parity::None;
  if (o.handshake) {
    port.handshake = *o.handshake == "rtscts" ? common::Handshake::RtsCts
                     : *o.handshake == "none" ? common::Handshake::None : common::Handshake::XonXoff;
  }
  return port;
}

int run(const StreamOptions& o) {
  dnc::StreamRequest request;
  request.program = o.program;
  request.device = o.device;
  request.port = port_profile(o);
  request.machine = common::load_machine_profile(common::locate_profile(common::ProfileKind::Machine, o.machine));
  request.journal = o.journal;
  request.check = dnc::parse_check_mode(o.check);
  request.progress = parse_progress_style(o.progress);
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
  sub->add_option("--baud", o->baud, "Baud rate (overrides the port profile)");
  sub->add_option("--data-bits", o->data_bits, "Data bits")->check(CLI::IsMember({7, 8}));
  sub->add_option("--parity", o->parity, "Parity")->check(CLI::IsMember({"none", "even", "odd"}));
  sub->add_option("--stop-bits", o->stop_bits, "Stop bits")->check(CLI::IsMember({1, 2}));
  sub->add_option("--handshake", o->handshake, "Handshake")->check(CLI::IsMember({"xonxoff", "rtscts", "none"}));
  sub->add_option("--journal", o->journal, "Journal file (default PROGRAM.journal)");
  sub->add_option("--check", o->check, "Check each block before sending: strict stops, warn logs, off")
      ->check(CLI::IsMember({"strict", "warn", "off"}));
  sub->add_option("--progress", o->progress, "Progress display: auto (bar on a terminal), bar, lines, none")
      ->check(CLI::IsMember({"auto", "bar", "lines", "none"}));
  table.push_back({sub, [o]() { return run(*o); }});
}

}  // namespace app
