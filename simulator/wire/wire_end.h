#pragma once
// WireEnd: the control's end of the line a sender talks to, as the session reads and writes it:
//
//   PtyMaster (pty/pty_master.h)      a pseudo-tty: the sender opens /dev/pts/N as its serial port
//   TcpWireEnd (wire/tcp_wire_end.h)  a TCP listener: the sender connects as to a serial device server
//
// Reads never block; "no sender" means nobody has the line open (yet, or any more).
#include <cstddef>
#include <optional>
#include <string>

namespace simulator {

/// What one non-blocking read returned.
struct WireRead {
  enum class Kind { Data, Status, WouldBlock, NoSender };
  Kind kind = Kind::WouldBlock;
  std::size_t bytes = 0;     // Data: bytes stored in the caller's buffer
  unsigned char status = 0;  // Status (pty packet mode only): TIOCPKT_* flags
};

class WireEnd {
 public:
  virtual ~WireEnd() = default;
  /// What the sender opens: "/dev/pts/7" or "tcp://127.0.0.1:40123".
  virtual std::string address() const = 0;
  virtual bool is_open() const = 0;
  /// A descriptor that becomes readable when the sender writes (for an Asio wait), or -1: poll by tick.
  virtual int wait_fd() const = 0;
  /// Reads at most `max_data` data bytes into `out` (which must hold max_data bytes), or one status packet.
  virtual WireRead read(char* out, std::size_t max_data) = 0;
  /// Writes bytes to the sender (XON/XOFF); false when the line is gone or the write would block.
  virtual bool write(const char* bytes, std::size_t count) = 0;
  /// Why the sender's line settings cannot talk to an interface at `baud` / `stop_bits`, where the line
  /// shows them (a pty's termios); nullopt when they agree or cannot be seen.
  virtual std::optional<std::string> sender_line_mismatch(int baud, int stop_bits) const = 0;
  /// True when the sender's kernel stops its output at our XOFF (a pty slave with IXON).
  virtual bool sender_obeys_xoff(unsigned char xoff_char) const = 0;
  /// Closes the line: the sender's next read or write fails (a dead line).
  virtual void close() = 0;
};

}  // namespace simulator
