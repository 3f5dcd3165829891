#pragma once
// Line: what a job streams over, seen by the streamer and the receiver: a descriptor to read and write, how
// much output is still queued below us, modem lines, and a way to drop queued output. Opened by open_line():
//
//   "/dev/ttyS0", "/dev/pts/4"       SerialLine (serial_line.h): a local tty, exclusive
//   "tcp://HOST:PORT"                TcpLine (tcp_line.h): a serial device server's raw TCP port
//   "rfc2217://HOST:PORT"            Rfc2217Line (rfc2217_line.h): the same, the line set over Telnet
//
// Both carry the same bytes with the same pacing and XON/XOFF: the streamer never asks which it has.
#include <cstddef>
#include <memory>
#include <string>

#include "common/port_profile.h"

namespace dnc {

class Line {
 public:
  virtual ~Line() = default;
  /// The open descriptor (owned by the line), for boost::asio::posix::stream_descriptor (non-owning use:
  /// release() it before the descriptor object dies).
  virtual int fd() const = 0;
  /// What the user named: the tty path or the tcp:// address.
  virtual const std::string& device() const = 0;
  /// Bytes still queued below us for output (the tty driver's or the socket's), 0 when it does not tell.
  virtual std::size_t output_queue_bytes() const = 0;
  /// False when RTS/CTS cannot be seen on this line (a pty, a raw TCP port).
  virtual bool has_modem_lines() const = 0;
  /// Drops pending output where the line can (a tty's driver queue): used when a job is aborted mid-block.
  virtual void discard_output() = 0;
  /// Of `n` bytes just read into `data`, keeps the control's own (in place) and returns how many: a Telnet
  /// line strips its commands and answers them. Others keep all.
  virtual std::size_t filter_input(char* /*data*/, std::size_t n) { return n; }
};

/// Opens `port` with `profile`'s line settings: a tcp:// or rfc2217:// address or a tty path. Throws InputError for a
/// bad address or setting, RuntimeError when the line cannot be opened (busy, refused, unreachable).
std::unique_ptr<Line> open_line(const std::string& port, const common::PortProfile& profile);

/// True when `port` names a network line (tcp://, rfc2217://), not a local tty.
bool is_network_port(const std::string& port);

}  // namespace dnc
