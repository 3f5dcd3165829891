#include "support/pty_sim.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "common/child_process.h"
#include "support/temp_dir.h"

namespace test_support {
namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

}  // namespace

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

SimProcess::SimProcess(const std::vector<std::string>& args) {
  char pattern[] = "/tmp/spiraldnc-sim-stderr-XXXXXX";
  const int err_fd = ::mkstemp(pattern);
  if (err_fd < 0) throw std::runtime_error("mkstemp failed");
  ::close(err_fd);
  stderr_path_ = pattern;
  std::vector<std::string> argv = {"sim"};
  argv.insert(argv.end(), args.begin(), args.end());
  child_ = std::make_unique<common::ChildProcess>(spiraldnc_binary(), argv, stderr_path_);
  // The first line: "port: /dev/pts/N".
  std::string line;
  try {
    line = child_->read_line(10);
  } catch (const std::exception& e) {
    line = e.what();
  }
  child_->close_stdout();  // later stdout lines go to a closed pipe: the simulator must not depend on them
  if (line.rfind("port: ", 0) != 0) {
    send_signal(SIGKILL);
    wait(5);
    throw std::runtime_error("sim did not print its port line; got '" + line + "'; stderr: " + stderr_text());
  }
  port_ = line.substr(6);
}

SimProcess::~SimProcess() {
  child_.reset();  // SIGTERM, then SIGKILL, and reaped
  ::unlink(stderr_path_.c_str());
}

pid_t SimProcess::pid() const { return child_->pid(); }

int SimProcess::wait(double timeout_s) {
  const int status = child_->wait(timeout_s);
  if (status >= 0) return status;
  child_->signal(SIGKILL);
  child_->wait(5);
  return -1;
}

void SimProcess::send_signal(int sig) { child_->signal(sig); }

std::string SimProcess::stderr_text() const { return slurp(stderr_path_); }

PtySender::PtySender(const std::string& port, bool kernel_ixon) {
  fd_ = ::open(port.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd_ < 0) throw std::runtime_error("open " + port + ": " + std::strerror(errno));
  termios tio{};
  ::tcgetattr(fd_, &tio);
  ::cfmakeraw(&tio);
  tio.c_cflag |= CLOCAL | CREAD;
  if (kernel_ixon) tio.c_iflag |= IXON;
  ::tcsetattr(fd_, TCSANOW, &tio);
}

PtySender::~PtySender() { close(); }

void PtySender::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

SendStats PtySender::write_all(std::string_view bytes, double stall_timeout_s) {
  SendStats s;
  auto last_progress = Clock::now();
  while (s.bytes_written < bytes.size()) {
    const ssize_t n = ::write(fd_, bytes.data() + s.bytes_written, bytes.size() - s.bytes_written);
    if (n > 0) {
      s.bytes_written += static_cast<std::size_t>(n);
      last_progress = Clock::now();
      continue;
    }
    if (n < 0 && errno != EAGAIN && errno != EINTR) {
      s.line_lost = true;
      break;
    }
    if (since(last_progress) > stall_timeout_s) {
      s.line_lost = true;
      break;
    }
    pollfd p{fd_, POLLOUT, 0};
    ::poll(&p, 1, 10);
    if (p.revents & (POLLHUP | POLLERR)) {
      s.line_lost = true;
      break;
    }
  }
  return s;
}

SendStats PtySender::write_with_flow(std::string_view bytes, double bytes_per_s, std::size_t chunk,
                                     double stall_timeout_s) {
  SendStats s;
  bool held = false;
  auto held_since = Clock::now();
  auto last_progress = Clock::now();
  const auto start = Clock::now();
  while (s.bytes_written < bytes.size()) {
    char in[64];
    const ssize_t r = ::read(fd_, in, sizeof in);
    for (ssize_t i = 0; i < r; ++i) {
      if (in[i] == 0x13 && !held) {
        held = true;
        held_since = Clock::now();
        ++s.xoff_seen;
      } else if (in[i] == 0x11) {
        ++s.xon_seen;
        if (held) s.longest_hold_s = std::max(s.longest_hold_s, since(held_since));
        held = false;
        last_progress = Clock::now();
      }
    }
    if (r < 0 && errno == EIO) {
      s.line_lost = true;
      break;
    }
    if (since(last_progress) > stall_timeout_s) {
      s.line_lost = true;
      break;
    }
    // Pace: never ahead of bytes_per_s since the start.
    const double allowed = since(start) * bytes_per_s;
    if (held || static_cast<double>(s.bytes_written) >= allowed) {
      std::this_thread::sleep_for(std::chrono::microseconds(500));
      continue;
    }
    const std::size_t n = std::min(chunk, bytes.size() - s.bytes_written);
    const ssize_t w = ::write(fd_, bytes.data() + s.bytes_written, n);
    if (w > 0) {
      s.bytes_written += static_cast<std::size_t>(w);
      last_progress = Clock::now();
    } else if (w < 0 && errno != EAGAIN && errno != EINTR) {
      s.line_lost = true;
      break;
    }
  }
  return s;
}

std::string PtySender::read_for(double wait_s) {
  std::string got;
  const auto start = Clock::now();
  while (since(start) < wait_s) {
    char in[64];
    const ssize_t r = ::read(fd_, in, sizeof in);
    if (r > 0)
      got.append(in, static_cast<std::size_t>(r));
    else
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return got;
}

std::string make_test_program(std::size_t segments, double step_mm, double feed_mm_per_min) {
  std::string p = "%_N_TEST_MPF\n;$PATH=/_N_MPF_DIR\nG90 G17 G71 G94\nT1 D1\nS10000 M3\nG0 X0 Y0 Z5\n";
  char line[96];
  std::snprintf(line, sizeof line, "G1 Z0 F%.0f\n", feed_mm_per_min);
  p += line;
  double x = 0, y = 0;
  for (std::size_t i = 0; i < segments; ++i) {
    // A square spiral: direction turns every few segments, so consecutive blocks differ.
    const std::size_t leg = i / 5;
    switch (leg % 4) {
      case 0:
        x += step_mm;
        break;
      case 1:
        y += step_mm;
        break;
      case 2:
        x -= step_mm * 0.9;
        break;
      default:
        y -= step_mm * 0.9;
        break;
    }
    std::snprintf(line, sizeof line, "X%.3f Y%.3f\n", x, y);
    p += line;
  }
  p += "G0 Z10\nM5\nM30\n";
  return p;
}

}  // namespace test_support
