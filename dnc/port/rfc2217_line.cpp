#include "dnc/port/rfc2217_line.h"

#include <poll.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>

#include "common/error.h"

namespace dnc {
namespace {

std::string as_tcp(const std::string& address) {
  const std::string scheme = "rfc2217://";
  if (address.compare(0, scheme.size(), scheme) != 0)
    throw common::InputError(address + ": not an rfc2217:// address (expected rfc2217://HOST:PORT)");
  return "tcp://" + address.substr(scheme.size());
}

// "baud 19200, not 38400" for each setting the server confirmed otherwise than asked.
std::string differences(const Rfc2217Settings& got, const Rfc2217Settings& want) {
  std::string out;
  const auto add = [&](const char* name, auto a, auto b) {
    if (a != b)
      out += (out.empty() ? "" : ", ") + std::string(name) + " " + std::to_string(a) + ", not " + std::to_string(b);
  };
  add("baud", *got.baud, *want.baud);
  add("data bits", +*got.data_bits, +*want.data_bits);
  add("parity code", +*got.parity, +*want.parity);
  add("stop bits", +*got.stop_bits, +*want.stop_bits);
  add("flow control code", +*got.control, +*want.control);
  return out;
}

}  // namespace

Rfc2217Line::Rfc2217Line(const std::string& address, const common::PortProfile& profile, double setup_timeout_s)
    : address_(address) {
  try {
    tcp_ = std::make_unique<TcpLine>(as_tcp(address));
  } catch (const common::InputError& e) {
    throw common::InputError(std::string(e.what()).replace(0, 6, "rfc2217://"));
  } catch (const common::RuntimeError& e) {
    throw common::RuntimeError(address + std::string(e.what()).substr(as_tcp(address).size()));
  }
  send(codec_.opening() + Rfc2217Codec::line_settings(profile));
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(setup_timeout_s);
  char buf[512];
  while (!codec_.confirmed().complete()) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(until - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      throw common::RuntimeError(address_ + ": the device server did not confirm the line settings within " +
                                 std::to_string(static_cast<int>(setup_timeout_s)) + " s (is it an RFC 2217 port?)");
    }
    pollfd p{fd(), POLLIN, 0};
    if (::poll(&p, 1, static_cast<int>(left.count())) <= 0) continue;
    const ssize_t n = ::read(fd(), buf, sizeof buf);
    if (n == 0 || (n < 0 && errno != EAGAIN && errno != EINTR))
      throw common::RuntimeError(address_ + ": the device server closed the connection while setting the line");
    // The control's bytes before the line was set (a start XON) are dropped: it repeats them.
    if (n > 0) filter_input(buf, static_cast<std::size_t>(n));
  }
  const Rfc2217Settings want = Rfc2217Codec::expected(profile);
  if (const std::string diff = differences(codec_.confirmed(), want); !diff.empty())
    throw common::RuntimeError(address_ + ": the device server set " + diff);
  spdlog::debug("{}: line set: {} baud", address_, *codec_.confirmed().baud);
}

std::size_t Rfc2217Line::filter_input(char* data, std::size_t n) {
  scratch_.clear();
  std::string replies;
  codec_.decode(data, n, scratch_, replies);
  if (!replies.empty()) send(replies);
  std::memcpy(data, scratch_.data(), scratch_.size());
  return scratch_.size();
}

void Rfc2217Line::send(const std::string& bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd(), bytes.data() + done, bytes.size() - done);
    if (n > 0) {
      done += static_cast<std::size_t>(n);
    } else if (n < 0 && (errno == EAGAIN || errno == EINTR)) {
      pollfd p{fd(), POLLOUT, 0};
      ::poll(&p, 1, 100);
    } else {
      throw common::RuntimeError(address_ + ": write to the device server failed (" + std::strerror(errno) + ")");
    }
  }
}

}  // namespace dnc
