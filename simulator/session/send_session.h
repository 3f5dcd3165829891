#pragma once
// SendSession: the control sends a stored program, as the operator's "send" softkey does (program output
// over V24), on its own pty. It waits for a receiver: the slave opened, then that receiver's XON (or a
// second of quiet), and sends
//
//   leader | the program, each line with the port profile's line end | trailer | EOT (when the profile has one)
//   (leader and trailer: the port profile's leader_bytes / trailer_bytes of leader_char)
//
// paced at the line rate (WirePacer), holding at the receiver's XOFF until its XON.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>

#include "common/port_profile.h"

namespace simulator {

struct SendOptions {
  common::PortProfile port;
  int baud = 19200;
  std::filesystem::path program;
  std::optional<std::filesystem::path> link;  // symlink to the slave
};

struct SendResult {
  std::size_t bytes_sent = 0;
  double seconds = 0;  // first byte to last byte written
  std::size_t xoff_holds = 0;
  int exit_code = 0;  // 0 sent; 1 the receiver closed the line midway
};

/// What goes on the wire for `program`: leader, lines with the profile's line end, trailer, EOT.
std::string punch_image(std::string_view program, const common::PortProfile& port);

/// Opens the pty, prints "port: /dev/pts/N" (flushed) first, sends, and returns when done. Throws
/// common::InputError when the program cannot be read, common::RuntimeError when the pty cannot be opened.
SendResult run_send_session(const SendOptions& options, std::ostream& out);

}  // namespace simulator
