#pragma once
// PtyController: the controller's side of a real pseudo-tty, played by a test thread (header-only: the test
// glob compiles *_test.cpp only). It models what matters to the streamer:
//   - the wire: bytes are taken from the master no faster than line_bytes_per_s (a pty has no pacing);
//   - a receive buffer of buffer_bytes drained ("executed") at execute_bytes_per_s, XOFF when fewer than
//     xoff_free_below bytes are free, XON when more than xon_free_above are free (start with XON optional);
//   - bytes received after each XOFF until the next XON (max over holds), overflow past the buffer's end;
//   - faults: drop_at_byte (master closed: the line goes dead), hold_xoff_s (XOFF sent and held).
// Everything received is kept (tests use small programs) with the executed prefix length.
#include <fcntl.h>
#include <poll.h>
#include <pthread.h>
#include <sched.h>
#include <sys/resource.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>

namespace dnc_test {

struct ControllerSettings {
  double line_bytes_per_s = 11520;
  std::size_t buffer_bytes = 4096;
  std::size_t xoff_free_below = 120;
  std::size_t xon_free_above = 1024;
  double execute_bytes_per_s = 1e12;  // drain rate of the buffer
  bool start_with_xon = false;
  std::size_t drop_at_byte = 0;  // 0: never
  double hold_xoff_s = 0;        // >0: XOFF once the first bytes arrived, held this long
  unsigned char eot = 0x1A;      // stop when it arrives (0: never)
};

class PtyController {
 public:
  explicit PtyController(ControllerSettings s) : s_(s) {
    master_ = ::posix_openpt(O_RDWR | O_NOCTTY);
    if (master_ < 0 || ::grantpt(master_) != 0 || ::unlockpt(master_) != 0) throw std::runtime_error("posix_openpt");
    slave_name_ = ::ptsname(master_);
    termios tio{};
    ::tcgetattr(master_, &tio);
    ::cfmakeraw(&tio);
    ::tcsetattr(master_, TCSANOW, &tio);
    thread_ = std::thread([this] { loop(); });
  }
  ~PtyController() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
    if (master_ >= 0) ::close(master_);
  }
  PtyController(const PtyController&) = delete;
  PtyController& operator=(const PtyController&) = delete;

  const std::string& port() const { return slave_name_; }
  /// Waits until the EOT arrived, the line was dropped or `timeout_s` passed; true unless timed out.
  bool wait_done(double timeout_s) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (!done_ && std::chrono::steady_clock::now() < until)
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    return done_;
  }
  std::string received() const {
    std::lock_guard lock(m_);
    return received_;
  }
  std::size_t executed_bytes() const {
    std::lock_guard lock(m_);
    return executed_;
  }
  std::size_t max_after_xoff() const { return max_after_xoff_; }
  std::size_t xoff_sent() const { return xoff_sent_; }
  bool overflow() const { return overflow_; }
  bool dropped() const { return dropped_; }
  /// Seconds from the first byte to the last one received.
  double receive_seconds() const { return std::chrono::duration<double>(last_byte_ - first_byte_).count(); }

 private:
  void send(unsigned char c) { (void)!::write(master_, &c, 1); }

  void loop() {
    using Clock = std::chrono::steady_clock;
    // A controller's UART is never late: run this thread at real-time priority when allowed (else nice -10).
    sched_param rt{};
    rt.sched_priority = 10;
    if (pthread_setschedparam(pthread_self(), SCHED_FIFO, &rt) != 0) ::setpriority(PRIO_PROCESS, 0, -10);
    const auto start = Clock::now();
    auto last = start;
    double wire_credit = 0, exec_credit = 0;
    std::size_t level = 0, after = 0;
    bool held = false;
    auto hold_started = start;
    auto last_start_xon = start - std::chrono::seconds(1);
    char buf[512];
    while (!stop_ && !done_) {
      pollfd p{master_, POLLIN, 0};
      ::poll(&p, 1, 1);
      const auto now = Clock::now();
      const double dt = std::chrono::duration<double>(now - last).count();
      last = now;
      wire_credit = std::min(wire_credit + dt * s_.line_bytes_per_s, 64.0);
      exec_credit += dt * s_.execute_bytes_per_s;
      const auto drain = static_cast<std::size_t>(std::min<double>(exec_credit, double(level)));
      exec_credit -= double(drain);
      if (level == 0) exec_credit = std::min(exec_credit, 1.0);
      level -= drain;
      {
        std::lock_guard lock(m_);
        executed_ += drain;
      }
      if (s_.hold_xoff_s > 0 && !held && !received_.empty()) {  // operator feed hold after the first bytes
        send(0x13);
        held = true;
        ++xoff_sent_;
        after = 0;
        hold_started = now;
      }
      if (s_.hold_xoff_s > 0 && held && std::chrono::duration<double>(now - hold_started).count() >= s_.hold_xoff_s) {
        s_.hold_xoff_s = 0;
      }
      // "Start with XON": repeated until the sender's first byte (an XON sent before it opened is lost).
      if (s_.start_with_xon && received_.empty() && now - last_start_xon > std::chrono::milliseconds(100)) {
        send(0x11);
        last_start_xon = now;
      }
      const std::size_t free_bytes = s_.buffer_bytes - std::min(level, s_.buffer_bytes);
      if (held && s_.hold_xoff_s == 0 && free_bytes > s_.xon_free_above) {
        send(0x11);
        held = false;
      }
      const auto may = static_cast<std::size_t>(wire_credit);
      if (may == 0 || !(p.revents & POLLIN)) {
        std::this_thread::sleep_for(std::chrono::microseconds(200));
        continue;
      }
      const ssize_t n = ::read(master_, buf, std::min(may, sizeof buf));
      if (n <= 0) {
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
        continue;
      }
      wire_credit -= double(n);
      if (received_.empty()) first_byte_ = now;
      last_byte_ = now;
      std::lock_guard lock(m_);
      for (ssize_t i = 0; i < n; ++i) {
        received_.push_back(buf[i]);
        if (held) max_after_xoff_ = std::max(max_after_xoff_.load(), ++after);
        if (++level > s_.buffer_bytes) overflow_ = true;
        // A UART control decides per received byte: XOFF as soon as free space falls below the threshold.
        if (!held && s_.buffer_bytes - std::min(level, s_.buffer_bytes) < s_.xoff_free_below) {
          send(0x13);
          held = true;
          ++xoff_sent_;
          after = 0;
        }
        if (s_.eot && static_cast<unsigned char>(buf[i]) == s_.eot) done_ = true;
        if (s_.drop_at_byte && received_.size() >= s_.drop_at_byte) {
          ::close(master_);
          master_ = -1;
          dropped_ = true;
          done_ = true;
          return;
        }
      }
    }
  }

  ControllerSettings s_;
  int master_ = -1;
  std::string slave_name_;
  std::thread thread_;
  mutable std::mutex m_;
  std::string received_;
  std::size_t executed_ = 0;
  std::atomic<std::size_t> max_after_xoff_{0};
  std::atomic<std::size_t> xoff_sent_{0};
  std::atomic<bool> overflow_{false}, dropped_{false}, done_{false}, stop_{false};
  std::chrono::steady_clock::time_point first_byte_{}, last_byte_{};
};

}  // namespace dnc_test
