#include "app/commands/stream_options.h"

#include "common/error.h"

namespace app {

void add_line_cli_options(CLI::App& command, StreamCliOptions& o) {
  command.add_option("--baud", o.baud, "Baud rate (overrides the port profile)");
  command.add_option("--data-bits", o.data_bits, "Data bits")->check(CLI::IsMember({7, 8}));
  command.add_option("--parity", o.parity, "Parity")->check(CLI::IsMember({"none", "even", "odd"}));
  command.add_option("--stop-bits", o.stop_bits, "Stop bits")->check(CLI::IsMember({1, 2}));
  command.add_option("--handshake", o.handshake, "Handshake: xonxoff, rtscts or none (overrides the port profile)")
      ->check(CLI::IsMember({"xonxoff", "rtscts", "none"}));
}

void add_stream_cli_options(CLI::App& command, StreamCliOptions& o, bool line_settings, bool journal) {
  if (line_settings) add_line_cli_options(command, o);
  if (journal) command.add_option("--journal", o.journal, "Journal file (default PROGRAM.journal)");
  command.add_option("--check", o.check, "Check each block before sending: strict stops, warn logs, off")
      ->check(CLI::IsMember({"strict", "warn", "off"}));
  command.add_option("--progress", o.progress, "Progress display: auto (bar on a terminal), bar, lines, none")
      ->check(CLI::IsMember({"auto", "bar", "lines", "none"}));
}

common::PortProfile with_line_settings(common::PortProfile port, const StreamCliOptions& o) {
  if (o.baud) {
    if (!common::is_standard_baud(*o.baud))
      throw common::InputError("--baud " + std::to_string(*o.baud) + ": not a standard rate");
    port.baud = *o.baud;
  }
  if (o.data_bits) port.data_bits = *o.data_bits;
  if (o.stop_bits) port.stop_bits = *o.stop_bits;
  if (o.parity)
    port.parity = *o.parity == "even"  ? common::Parity::Even
                  : *o.parity == "odd" ? common::Parity::Odd
                                       : common::Parity::None;
  if (o.handshake)
    port.handshake = *o.handshake == "rtscts" ? common::Handshake::RtsCts
                     : *o.handshake == "none" ? common::Handshake::None
                                              : common::Handshake::XonXoff;
  return port;
}

}  // namespace app
