#include "app/dryrun/child_process.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <thread>

#include "common/error.h"

namespace app {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace

ChildProcess::ChildProcess(const std::string& binary, const std::vector<std::string>& args) {
  int pipe_fds[2];
  if (::pipe2(pipe_fds, O_CLOEXEC) != 0)
    throw common::RuntimeError(std::string("cannot create a pipe: ") + std::strerror(errno));
  std::vector<std::string> argv_storage = {"spiraldnc"};
  argv_storage.insert(argv_storage.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_storage) argv.push_back(a.data());
  argv.push_back(nullptr);

  pid_ = ::fork();
  if (pid_ < 0) throw common::RuntimeError(std::string("cannot start a process: ") + std::strerror(errno));
  if (pid_ == 0) {
    ::dup2(pipe_fds[1], STDOUT_FILENO);
    ::execv(binary.c_str(), argv.data());
    ::_exit(127);
  }
  ::close(pipe_fds[1]);
  stdout_fd_ = pipe_fds[0];
}

std::string ChildProcess::self_binary() {
  char path[4096];
  const ssize_t n = ::readlink("/proc/self/exe", path, sizeof path - 1);
  if (n <= 0) throw common::RuntimeError("cannot find the spiraldnc executable (/proc/self/exe)");
  return std::string(path, static_cast<std::size_t>(n));
}

ChildProcess::~ChildProcess() {
  if (!exited_ && pid_ > 0) {
    signal(SIGTERM);
    if (wait(3.0) < 0) {
      signal(SIGKILL);
      wait(3.0);
    }
  }
  if (stdout_fd_ >= 0) ::close(stdout_fd_);
}

std::string ChildProcess::read_line(double timeout_s) {
  const auto start = Clock::now();
  for (;;) {
    if (const auto nl = pending_.find('\n'); nl != std::string::npos) {
      std::string line = pending_.substr(0, nl);
      pending_.erase(0, nl + 1);
      return line;
    }
    const double left_s = timeout_s - seconds_since(start);
    if (left_s <= 0) throw common::RuntimeError("the simulator did not answer within " + std::to_string(timeout_s) + " s");
    pollfd p{stdout_fd_, POLLIN, 0};
    const int ready = ::poll(&p, 1, static_cast<int>(left_s * 1000) + 1);
    if (ready < 0 && errno != EINTR) throw common::RuntimeError(std::string("poll: ") + std::strerror(errno));
    if (ready <= 0) continue;
    char buf[512];
    const ssize_t n = ::read(stdout_fd_, buf, sizeof buf);
    if (n == 0) throw common::RuntimeError("the simulator exited before it was ready");
    if (n > 0) pending_.append(buf, static_cast<std::size_t>(n));
  }
}

int ChildProcess::wait(double timeout_s) {
  if (exited_) return status_;
  const auto start = Clock::now();
  for (;;) {
    int raw = 0;
    const pid_t r = ::waitpid(pid_, &raw, WNOHANG);
    if (r == pid_) {
      exited_ = true;
      status_ = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
      return status_;
    }
    if (r < 0 && errno != EINTR) {
      exited_ = true;
      return status_ = -1;
    }
    if (seconds_since(start) >= timeout_s) return -1;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

void ChildProcess::signal(int signal_number) {
  if (!exited_ && pid_ > 0) ::kill(pid_, signal_number);
}

}  // namespace app
