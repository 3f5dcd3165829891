#pragma once
// PortProfile: the RS-232 line settings and the framing of a program on the wire (config/ports/*.toml).
// Values the notes mark UNVERIFIED for the 802D (end-of-transmission character, line settings offered)
// are settings here, never constants in code.
#include <filesystem>
#include <optional>
#include <string>

namespace common {

enum class Parity { None, Even, Odd };
enum class Handshake { XonXoff, RtsCts, None };
enum class LineEnding { Lf, CrLf };
enum class XoffTimeoutAction { Wait, Abort };

struct PortProfile {
  std::string name;
  // [line]
  int baud = 19200;
  int data_bits = 8;  // 7 or 8
  Parity parity = Parity::None;
  int stop_bits = 1;  // 1 or 2
  Handshake handshake = Handshake::XonXoff;
  // [xonxoff]
  unsigned char xon_char = 0x11;   // DC1
  unsigned char xoff_char = 0x13;  // DC3
  bool start_with_xon = false;     // the sender waits for the control's first XON before sending
  // [framing]
  LineEnding line_ending = LineEnding::Lf;
  std::optional<unsigned char> end_of_transmission_char = 0x1A;  // none: nothing is sent after M30
  std::size_t leader_bytes = 0;  // count of leader_char sent before the program (tape leader)
  std::size_t trailer_bytes = 0;
  unsigned char leader_char = 0x00;  // bytes below 0x20 other than LF are ignored by the control
  // [timeouts]
  double xoff_warn_s = 30;  // warn when held by XOFF this long
  double xoff_abort_s = 0;  // 0: keep waiting; else abort after this long
  XoffTimeoutAction xoff_timeout_action = XoffTimeoutAction::Wait;
  double write_timeout_s = 10;  // a write that makes no progress this long is a dead line
  double start_timeout_s = 60;  // with start_with_xon: how long to wait for the first XON

  /// Bits on the wire per character: start + data + parity + stop.
  int bits_per_char() const { return 1 + data_bits + (parity == Parity::None ? 0 : 1) + stop_bits; }
  /// Bytes per second the line carries at this baud and framing.
  double line_bytes_per_s() const { return static_cast<double>(baud) / bits_per_char(); }
};

/// Loads and validates a port profile; every error names file, key and reason (InputError).
PortProfile load_port_profile(const std::filesystem::path& path);

/// The bundled default: config/ports/802d-default.toml.
PortProfile default_port_profile();

/// Standard baud rates a termios line can be set to; `is_standard_baud(19200)` is true.
bool is_standard_baud(int baud);

const char* to_string(Parity p);
const char* to_string(Handshake h);

}  // namespace common
