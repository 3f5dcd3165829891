#include "dnc/port/tcp_line.h"

#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>
#include <linux/sockios.h>

#include <cerrno>
#include <cstring>
#include <memory>

#include "common/error.h"

namespace dnc {
namespace {

constexpr int kSendBufferBytes = 4096;  // the kernel doubles it; the pacer keeps far less in flight

// Connects one resolved address within `timeout_ms`; the descriptor (non-blocking) or -1 with errno set.
int connect_within(const addrinfo& ai, int timeout_ms) {
  const int fd = ::socket(ai.ai_family, ai.ai_socktype | SOCK_NONBLOCK | SOCK_CLOEXEC, ai.ai_protocol);
  if (fd < 0) return -1;
  if (::connect(fd, ai.ai_addr, ai.ai_addrlen) != 0 && errno != EINPROGRESS) {
    const int err = errno;
    ::close(fd);
    errno = err;
    return -1;
  }
  pollfd p{fd, POLLOUT, 0};
  int err = 0;
  socklen_t len = sizeof err;
  const int ready = ::poll(&p, 1, timeout_ms);
  if (ready <= 0 || ::getsockopt(fd, SOL_SOCKET, SO_ERROR, &err, &len) != 0 || err != 0) {
    ::close(fd);
    errno = ready == 0 ? ETIMEDOUT : (err != 0 ? err : errno);
    return -1;
  }
  return fd;
}

}  // namespace

TcpAddress parse_tcp_address(const std::string& address) {
  const std::string scheme = "tcp://";
  const auto bad = [&](const std::string& why) {
    return common::InputError(address + ": " + why + " (expected tcp://HOST:PORT)");
  };
  if (address.compare(0, scheme.size(), scheme) != 0) throw bad("not a tcp:// address");
  const std::string rest = address.substr(scheme.size());
  const std::size_t colon = rest.rfind(':');
  if (colon == std::string::npos || colon == 0) throw bad("no host or no port");
  TcpAddress out{rest.substr(0, colon), rest.substr(colon + 1)};
  if (out.host.size() > 2 && out.host.front() == '[' && out.host.back() == ']')
    out.host = out.host.substr(1, out.host.size() - 2);
  if (out.port.empty() || out.port.size() > 5 || out.port.find_first_not_of("0123456789") != std::string::npos ||
      std::stoi(out.port) < 1 || std::stoi(out.port) > 65535) {
    throw bad("port '" + out.port + "' is not 1..65535");
  }
  return out;
}

TcpLine::TcpLine(const std::string& address, double connect_timeout_s) : address_(address) {
  const TcpAddress where = parse_tcp_address(address);
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  if (const int rc = ::getaddrinfo(where.host.c_str(), where.port.c_str(), &hints, &found); rc != 0) {
    throw common::RuntimeError(address + ": cannot resolve '" + where.host + "' (" + ::gai_strerror(rc) + ")");
  }
  const std::unique_ptr<addrinfo, decltype(&::freeaddrinfo)> list(found, &::freeaddrinfo);
  int err = 0;
  for (const addrinfo* ai = found; ai && fd_ < 0; ai = ai->ai_next) {
    fd_ = connect_within(*ai, static_cast<int>(connect_timeout_s * 1000));
    if (fd_ < 0) err = errno;
  }
  if (fd_ < 0) throw common::RuntimeError(address + ": cannot connect (" + std::strerror(err) + ")");
  const int one = 1, send_buffer = kSendBufferBytes;
  ::setsockopt(fd_, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  ::setsockopt(fd_, SOL_SOCKET, SO_KEEPALIVE, &one, sizeof one);
  ::setsockopt(fd_, SOL_SOCKET, SO_SNDBUF, &send_buffer, sizeof send_buffer);
}

TcpLine::~TcpLine() {
  if (fd_ >= 0) ::close(fd_);
}

// Bytes not yet sent (SIOCOUTQNSD): those wait for the device server's window, as a tty's queue waits for
// its UART. Sent but unacknowledged bytes (SIOCOUTQ) are left out: they are in the server already, and the
// peer's delayed ACK would hold them there for tens of ms with the line idle.
std::size_t TcpLine::output_queue_bytes() const {
  int queued = 0;
  return ::ioctl(fd_, SIOCOUTQNSD, &queued) == 0 && queued > 0 ? static_cast<std::size_t>(queued) : 0;
}

}  // namespace dnc
