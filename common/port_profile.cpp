#include "common/port_profile.h"

#include <array>

#include "common/profile_locator.h"
#include "common/profile_reader.h"

namespace common {

bool is_standard_baud(int baud) {
  static constexpr std::array<int, 15> kRates = {50,   75,   110,   150,   300,   600,    1200,  2400,
                                                 4800, 9600, 19200, 38400, 57600, 115200, 230400};
  for (int r : kRates)
    if (r == baud) return true;
  return false;
}

const char* to_string(Parity p) {
  switch (p) {
    case Parity::None:
      return "none";
    case Parity::Even:
      return "even";
    case Parity::Odd:
      return "odd";
  }
  return "?";
}

const char* to_string(Handshake h) {
  switch (h) {
    case Handshake::XonXoff:
      return "xonxoff";
    case Handshake::RtsCts:
      return "rtscts";
    case Handshake::None:
      return "none";
  }
  return "?";
}

PortProfile load_port_profile(const std::filesystem::path& path) {
  ProfileReader r(path);
  PortProfile p;
  p.name = r.string("name");
  p.baud = static_cast<int>(r.integer("line.baud", 50, 230400));
  if (!is_standard_baud(p.baud)) r.fail("line.baud", std::to_string(p.baud) + " is not a standard baud rate");
  p.data_bits = static_cast<int>(r.integer("line.data_bits", 7, 8));
  const auto parity = r.choice("line.parity", {"none", "even", "odd"});
  p.parity = parity == "even" ? Parity::Even : parity == "odd" ? Parity::Odd : Parity::None;
  p.stop_bits = static_cast<int>(r.integer("line.stop_bits", 1, 2));
  const auto hs = r.choice("line.handshake", {"xonxoff", "rtscts", "none"});
  p.handshake = hs == "rtscts" ? Handshake::RtsCts : hs == "none" ? Handshake::None : Handshake::XonXoff;

  p.xon_char = static_cast<unsigned char>(r.integer_or("xonxoff.xon_char", 0x11, 0, 0x7f));
  p.xoff_char = static_cast<unsigned char>(r.integer_or("xonxoff.xoff_char", 0x13, 0, 0x7f));
  if (p.xon_char == p.xoff_char) r.fail("xonxoff.xoff_char", "must differ from xon_char");
  p.start_with_xon = r.boolean_or("xonxoff.start_with_xon", false);

  p.line_ending =
      r.choice_or("framing.line_ending", "LF", {"LF", "CRLF"}) == "CRLF" ? LineEnding::CrLf : LineEnding::Lf;
  const auto eot = r.integer_or("framing.end_of_transmission_char", 0x1A, -1, 0x7f);
  p.end_of_transmission_char = eot < 0 ? std::nullopt : std::optional<unsigned char>(static_cast<unsigned char>(eot));
  p.leader_bytes = r.integer_or("framing.leader_bytes", 0, 0, 4096);
  p.trailer_bytes = r.integer_or("framing.trailer_bytes", 0, 0, 4096);
  p.leader_char = static_cast<unsigned char>(r.integer_or("framing.leader_char", 0, 0, 0x1f));
  if (p.leader_char == '\n') r.fail("framing.leader_char", "LF ends a block; it cannot be leader");

  p.xoff_warn_s = r.number_or("timeouts.xoff_warn_s", 30, 0.1, 86400);
  p.xoff_abort_s = r.number_or("timeouts.xoff_abort_s", 0, 0, 86400);
  p.xoff_timeout_action = r.choice_or("timeouts.xoff_timeout_action", "wait", {"wait", "abort"}) == "abort"
                              ? XoffTimeoutAction::Abort
                              : XoffTimeoutAction::Wait;
  p.write_timeout_s = r.number_or("timeouts.write_timeout_s", 10, 0.1, 3600);
  p.start_timeout_s = r.number_or("timeouts.start_timeout_s", 60, 0.1, 86400);
  r.finish();
  return p;
}

PortProfile default_port_profile() { return load_port_profile(locate_profile(ProfileKind::Port, "802d-default")); }

}  // namespace common
