#pragma once
// ChildProcess: runs `spiraldnc <args...>` (this same executable, or another binary) as a separate process with
// its stdout on a pipe, the one way the program, its benchmarks and its tests start another process. The dry
// run starts the controller simulator exactly as a user would by hand, reads its first line
// (`port: /dev/pts/N`), and later collects its exit status. The destructor ends a child still running
// (SIGTERM, then SIGKILL after a grace period) so no simulator outlives the job.
#include <sys/types.h>

#include <string>
#include <vector>

namespace common {

class ChildProcess {
 public:
  /// Starts `binary` with `args` (argv[1..]); its stderr goes to `stderr_path` when given (created or
  /// truncated), else to ours. Throws common::RuntimeError when it cannot start.
  ChildProcess(const std::string& binary, const std::vector<std::string>& args, const std::string& stderr_path = "");
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  /// Reads one line of the child's stdout, without the newline, waiting at most `timeout_s`.
  /// Throws common::RuntimeError on timeout or when the child closes its stdout first.
  std::string read_line(double timeout_s);

  /// Stops reading the child's stdout (its later lines go to a closed pipe: it must not depend on them).
  void close_stdout();

  /// Waits at most `timeout_s` for the child to exit; returns its exit status (128 + signal when killed),
  /// or -1 on timeout (the child keeps running).
  int wait(double timeout_s);

  /// What the child used, once wait() has seen it exit (zeros before).
  struct Usage {
    double cpu_s = 0;  // user + system
    long peak_rss_kb = 0;
  };
  const Usage& usage() const { return usage_; }

  /// Sends `signal` to the child if it is still running.
  void signal(int signal_number);

  pid_t pid() const { return pid_; }

  /// The running executable's own path (/proc/self/exe resolved), to start another spiraldnc.
  static std::string self_binary();

 private:
  pid_t pid_ = -1;
  int stdout_fd_ = -1;
  std::string command_;  // the binary's name and its command word (`spiraldnc sim`), for messages
  std::string pending_;  // bytes read past the last line returned
  bool exited_ = false;
  int status_ = -1;
  Usage usage_;
};

}  // namespace common
