#pragma once
// Test helpers for anything that talks to the controller simulator through a real pseudo-tty:
//   SimProcess  runs `spiraldnc sim ...` as a separate process and reads its "port: /dev/pts/N" line;
//   PtySender   opens that port as a sender would (raw, with or without the kernel's IXON) and writes a
//               program: blocking writes (the kernel obeys XOFF), deaf (ignores XOFF), or a userland
//               sender that reads XON/XOFF itself and records how long it was held.
// POSIX, the standard library and common::ChildProcess only, so every test suite can use them (dnc tests too).
#include <sys/types.h>

#include <chrono>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace common {
class ChildProcess;
}  // namespace common

namespace test_support {

class SimProcess {
 public:
  /// Starts `spiraldnc sim <args...>`; waits up to 10 s for the port line (throws std::runtime_error).
  explicit SimProcess(const std::vector<std::string>& args);
  ~SimProcess();  // SIGTERM and reap if still running
  SimProcess(const SimProcess&) = delete;
  SimProcess& operator=(const SimProcess&) = delete;

  const std::string& port() const { return port_; }
  pid_t pid() const;
  /// Waits for the exit; returns the exit status, or -1 after `timeout_s` (the process is then killed).
  int wait(double timeout_s);
  void send_signal(int sig);
  /// Everything the simulator wrote to stderr so far.
  std::string stderr_text() const;

 private:
  std::unique_ptr<common::ChildProcess> child_;
  std::string port_;
  std::string stderr_path_;
};

struct SendStats {
  std::size_t bytes_written = 0;
  std::size_t xoff_seen = 0;
  std::size_t xon_seen = 0;
  double longest_hold_s = 0;  // longest time between an XOFF and the next XON (userland sender)
  bool line_lost = false;     // a write failed (EIO, hang-up) or made no progress for the timeout
};

class PtySender {
 public:
  /// Opens `port` read/write, raw 8N1; `kernel_ixon` sets IXON so the kernel obeys the control's XOFF.
  PtySender(const std::string& port, bool kernel_ixon);
  ~PtySender();
  PtySender(const PtySender&) = delete;
  PtySender& operator=(const PtySender&) = delete;

  /// Writes everything with blocking semantics (the kernel holds us while stopped); stops on an error or
  /// when no byte could be written for `stall_timeout_s`.
  SendStats write_all(std::string_view bytes, double stall_timeout_s = 10);
  /// Userland XON/XOFF: writes `chunk` bytes at a time at about `bytes_per_s`, stops at XOFF, goes on at XON.
  SendStats write_with_flow(std::string_view bytes, double bytes_per_s, std::size_t chunk = 8,
                            double stall_timeout_s = 10);
  /// Flow characters (or anything) the control sent, read for up to `wait_s`.
  std::string read_for(double wait_s);
  void close();
  int fd() const { return fd_; }

 private:
  int fd_ = -1;
};

/// A small 802D program: header, setup, `segments` G1 moves of `step_mm` along a square spiral at `feed`,
/// retract, M5, M30. Lines end with LF.
std::string make_test_program(std::size_t segments, double step_mm, double feed_mm_per_min);

/// Reads a whole text file ("" when missing).
std::string slurp(const std::string& path);

}  // namespace test_support
