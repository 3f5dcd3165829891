#include "common/child_process.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <thread>

#include "common/error.h"

namespace common {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

}  // namespace

ChildProcess::ChildProcess(const std::string& binary, const std::vector<std::string>& args,
                           const std::string& stderr_path)
    : command_(std::filesystem::path(binary).filename().string()) {
  // Messages name the program and its command word (past options such as -q): "spiraldnc sim".
  const auto word = std::find_if(args.begin(), args.end(), [](const std::string& a) { return !a.starts_with("-"); });
  if (word != args.end()) command_ += " " + *word;
  const int err_fd =
      stderr_path.empty() ? -1 : ::open(stderr_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (!stderr_path.empty() && err_fd < 0)
    throw RuntimeError(stderr_path + ": cannot create (" + std::strerror(errno) + ")");
  int pipe_fds[2];
  if (::pipe2(pipe_fds, O_CLOEXEC) != 0) {
    if (err_fd >= 0) ::close(err_fd);
    throw RuntimeError(std::string("cannot create a pipe: ") + std::strerror(errno));
  }
  std::vector<std::string> argv_storage = {"spiraldnc"};
  argv_storage.insert(argv_storage.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_storage) argv.push_back(a.data());
  argv.push_back(nullptr);

  pid_ = ::fork();
  if (pid_ < 0) throw RuntimeError(std::string("cannot start a process: ") + std::strerror(errno));
  if (pid_ == 0) {
    ::dup2(pipe_fds[1], STDOUT_FILENO);
    if (err_fd >= 0) ::dup2(err_fd, STDERR_FILENO);
    ::execv(binary.c_str(), argv.data());
    ::_exit(127);
  }
  ::close(pipe_fds[1]);
  if (err_fd >= 0) ::close(err_fd);
  stdout_fd_ = pipe_fds[0];
}

void ChildProcess::close_stdout() {
  if (stdout_fd_ >= 0) ::close(stdout_fd_);
  stdout_fd_ = -1;
}

std::string ChildProcess::self_binary() {
  char path[4096];
  const ssize_t n = ::readlink("/proc/self/exe", path, sizeof path - 1);
  if (n <= 0) throw RuntimeError("cannot find the spiraldnc executable (/proc/self/exe)");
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
  if (stdout_fd_ < 0) throw RuntimeError(command_ + ": its output is no longer read");
  const auto start = Clock::now();
  for (;;) {
    if (const auto nl = pending_.find('\n'); nl != std::string::npos) {
      std::string line = pending_.substr(0, nl);
      pending_.erase(0, nl + 1);
      return line;
    }
    const double left_s = timeout_s - seconds_since(start);
    if (left_s <= 0) throw RuntimeError(command_ + " did not answer within " + std::to_string(timeout_s) + " s");
    pollfd p{stdout_fd_, POLLIN, 0};
    const int ready = ::poll(&p, 1, static_cast<int>(left_s * 1000) + 1);
    if (ready < 0 && errno != EINTR) throw RuntimeError(std::string("poll: ") + std::strerror(errno));
    if (ready <= 0) continue;
    char buf[512];
    const ssize_t n = ::read(stdout_fd_, buf, sizeof buf);
    if (n == 0) throw RuntimeError(command_ + " exited before it was ready");
    if (n > 0) pending_.append(buf, static_cast<std::size_t>(n));
  }
}

int ChildProcess::wait(double timeout_s) {
  if (exited_) return status_;
  const auto start = Clock::now();
  for (;;) {
    int raw = 0;
    rusage used{};
    const pid_t r = ::wait4(pid_, &raw, WNOHANG, &used);
    if (r == pid_) {
      exited_ = true;
      usage_.cpu_s = static_cast<double>(used.ru_utime.tv_sec + used.ru_stime.tv_sec) +
                     static_cast<double>(used.ru_utime.tv_usec + used.ru_stime.tv_usec) / 1e6;
      usage_.peak_rss_kb = used.ru_maxrss;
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

}  // namespace common
