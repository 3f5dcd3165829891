#include "dnc/receive/receive_job.h"

#include <poll.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <sstream>

#include "common/atomic_file.h"
#include "common/error.h"
#include "dnc/port/line.h"
#include "dnc/receive/punch_framer.h"
#include "engine/gcode/program_reader.h"

namespace dnc {
namespace {

using Clock = std::chrono::steady_clock;
// The tty layer holds 4 KB of input: ask the control to pause well before it fills, resume once drained.
constexpr int kXoffQueuedBytes = 2048;
constexpr int kXonQueuedBytes = 256;
constexpr int kPollMs = 20;

double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

void send_flow(const Line& line, unsigned char c) {
  while (::write(line.fd(), &c, 1) < 0 && errno == EINTR) {
  }
}

int queued_input(const Line& line) {
  int n = 0;
  return ::ioctl(line.fd(), FIONREAD, &n) == 0 ? n : 0;
}

// Phase 1: bytes off the line into the framer until EOT or the idle timeout.
void take_transfer(const ReceiveRequest& r, Line& line, PunchFramer& framer, ReceiveResult& out) {
  const bool xon_xoff = r.port.handshake == common::Handshake::XonXoff;
  if (xon_xoff) send_flow(line, r.port.xon_char);  // ready: a control that waits for XON may start
  const Clock::time_point opened = Clock::now();
  Clock::time_point first{}, last{};
  bool any = false, held = false;
  char buf[4096];
  while (!framer.ended()) {
    pollfd p{line.fd(), POLLIN, 0};
    const int ready = ::poll(&p, 1, kPollMs);
    if (ready < 0 && errno != EINTR) throw common::RuntimeError(line.device() + ": poll: " + std::strerror(errno));
    if (ready > 0 && (p.revents & (POLLERR | POLLNVAL)))
      throw common::RuntimeError(line.device() + ": the line failed while receiving");
    if (ready > 0 && (p.revents & (POLLIN | POLLHUP))) {
      ssize_t n = ::read(line.fd(), buf, sizeof buf);
      if (n < 0 && errno != EAGAIN && errno != EINTR)
        throw common::RuntimeError(line.device() + ": read: " + std::strerror(errno));
      if (n == 0 && is_network_port(line.device())) ::poll(nullptr, 0, kPollMs);  // the peer closed: idle
      if (n > 0) n = static_cast<ssize_t>(line.filter_input(buf, static_cast<std::size_t>(n)));
      if (n > 0) {
        if (!any) first = Clock::now();
        any = true;
        last = Clock::now();
        out.wire_bytes += static_cast<std::size_t>(n);
        framer.feed(buf, static_cast<std::size_t>(n));
      }
    }
    if (xon_xoff) {
      const int queued = queued_input(line);
      if (!held && queued > kXoffQueuedBytes) {
        send_flow(line, r.port.xoff_char);
        held = true;
        ++out.xoff_sent;
      } else if (held && queued < kXonQueuedBytes) {
        send_flow(line, r.port.xon_char);
        held = false;
      }
    }
    if (!any) {
      if (r.wait_s > 0 && since(opened) > r.wait_s)
        throw common::RuntimeError(line.device() + ": no data from the control within " +
                                   std::to_string(static_cast<int>(r.wait_s)) + " s");
      continue;
    }
    if (since(last) > r.idle_timeout_s) break;
  }
  if (!framer.started())
    throw common::RuntimeError(line.device() + ": " + std::to_string(out.wire_bytes) +
                               " bytes but no program header ('%' at the start of a line)");
  out.ended_by_eot = framer.ended();
  out.seconds = std::chrono::duration<double>(last - first).count();
  if (out.seconds > 0)
    out.line_fraction = static_cast<double>(out.wire_bytes) / (r.port.line_bytes_per_s() * out.seconds);
}

// Phase 2: the transfer through the program reader, as `post --check` reads it: its programs one after
// another (subprograms stored for the calls after them, engine/gcode/program_flow.h).
void check_text(const ReceiveRequest& r, const std::string& text, ReceiveResult& out) {
  std::istringstream in(text);
  engine::DiscardMoves ignore;
  engine::ReadOptions options;
  options.limits = r.limits;
  options.stop_at_first_error = false;
  options.require_header = true;
  const engine::ReadResult read = engine::read_program(in, ignore, options);
  out.errors = read.errors;
  out.program_name = read.program_name;
  // Programs: lines that start with their '%' header.
  out.programs = text.rfind('%', 0) == 0 ? 1 : 0;
  for (std::size_t at = text.find("\n%"); at != std::string::npos; at = text.find("\n%", at + 1)) ++out.programs;
  out.lines = read.lines;
}

}  // namespace

ReceiveResult receive_program(const ReceiveRequest& request) {
  if (!(request.idle_timeout_s > 0)) throw common::InputError("--timeout must be above 0 s");
  const std::unique_ptr<Line> opened = open_line(request.device, request.port);
  Line& line = *opened;
  PunchFramer framer(request.port.end_of_transmission_char);
  ReceiveResult out;
  take_transfer(request, line, framer, out);
  check_text(request, framer.text(), out);
  out.program_bytes = framer.text().size();
  common::write_file_atomically(request.output, framer.text());
  return out;
}

}  // namespace dnc
