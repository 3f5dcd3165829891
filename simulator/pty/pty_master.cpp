#include "simulator/pty/pty_master.h"

#include <fcntl.h>
#include <sys/ioctl.h>
#include <termios.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <utility>
#include <vector>

#include "common/error.h"

namespace simulator {
namespace {

[[noreturn]] void fail(const std::string& call) {
  throw common::RuntimeError("pty: " + call + " failed: " + std::strerror(errno));
}

void configure_slave(int master_fd, const common::PortProfile& port, int baud) {
  termios tio{};
  if (::tcgetattr(master_fd, &tio) != 0) fail("tcgetattr");
  ::cfmakeraw(&tio);
  tio.c_cflag &= ~static_cast<tcflag_t>(CSIZE | PARENB | PARODD | CSTOPB | CRTSCTS);
  tio.c_cflag |= (port.data_bits == 7 ? CS7 : CS8) | CREAD | CLOCAL;
  if (port.parity != common::Parity::None) tio.c_cflag |= PARENB;
  if (port.parity == common::Parity::Odd) tio.c_cflag |= PARODD;
  if (port.stop_bits == 2) tio.c_cflag |= CSTOPB;
  if (port.handshake == common::Handshake::RtsCts) tio.c_cflag |= CRTSCTS;
  tio.c_iflag &= ~static_cast<tcflag_t>(IXON | IXOFF | IXANY);
  tio.c_cc[VSTART] = port.xon_char;
  tio.c_cc[VSTOP] = port.xoff_char;
  tio.c_cc[VMIN] = 1;
  tio.c_cc[VTIME] = 0;
  const speed_t speed = termios_speed_for(baud);
  ::cfsetispeed(&tio, speed);
  ::cfsetospeed(&tio, speed);
  if (::tcsetattr(master_fd, TCSANOW, &tio) != 0) fail("tcsetattr");
}

}  // namespace

constexpr std::array<std::pair<int, speed_t>, 15> kSpeeds{{{50, B50},
                                                           {75, B75},
                                                           {110, B110},
                                                           {150, B150},
                                                           {300, B300},
                                                           {600, B600},
                                                           {1200, B1200},
                                                           {2400, B2400},
                                                           {4800, B4800},
                                                           {9600, B9600},
                                                           {19200, B19200},
                                                           {38400, B38400},
                                                           {57600, B57600},
                                                           {115200, B115200},
                                                           {230400, B230400}}};

unsigned int termios_speed_for(int baud) {
  speed_t best = B50;
  for (const auto& [rate, constant] : kSpeeds)
    if (baud >= rate) best = constant;
  return best;
}

PtyMaster::PtyMaster(const common::PortProfile& port, int baud) {
  fd_ = ::posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd_ < 0) fail("posix_openpt");
  try {
    if (::grantpt(fd_) != 0) fail("grantpt");
    if (::unlockpt(fd_) != 0) fail("unlockpt");
    std::array<char, 128> name{};
    if (::ptsname_r(fd_, name.data(), name.size()) != 0) fail("ptsname_r");
    slave_path_ = name.data();
    configure_slave(fd_, port, baud);
    int on = 1;
    if (::ioctl(fd_, TIOCPKT, &on) != 0) fail("ioctl(TIOCPKT)");
  } catch (...) {
    ::close(fd_);
    fd_ = -1;
    throw;
  }
}

PtyMaster::~PtyMaster() { close(); }

void PtyMaster::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

WireRead PtyMaster::read(char* out, std::size_t max_data) {
  WireRead result;
  if (fd_ < 0 || max_data == 0) return result;
  // One extra byte for the packet-mode header; a small stack buffer keeps this allocation-free.
  std::array<char, 4097> local;
  std::vector<char> large;
  char* buf = local.data();
  if (max_data + 1 > local.size()) {
    large.resize(max_data + 1);
    buf = large.data();
  }
  const ssize_t n = ::read(fd_, buf, max_data + 1);
  if (n < 0) {
    if (errno == EAGAIN || errno == EINTR) return result;
    result.kind = WireRead::Kind::NoSender;  // EIO: nobody has the slave open
    return result;
  }
  if (n == 0) {
    result.kind = WireRead::Kind::NoSender;
    return result;
  }
  if (buf[0] != TIOCPKT_DATA) {
    result.kind = WireRead::Kind::Status;
    result.status = static_cast<unsigned char>(buf[0]);
    return result;
  }
  result.kind = WireRead::Kind::Data;
  result.bytes = static_cast<std::size_t>(n - 1);
  std::memcpy(out, buf + 1, result.bytes);
  return result;
}

bool PtyMaster::write(const char* bytes, std::size_t count) {
  if (fd_ < 0) return false;
  while (count > 0) {
    const ssize_t n = ::write(fd_, bytes, count);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    bytes += n;
    count -= static_cast<std::size_t>(n);
  }
  return true;
}

std::optional<std::string> PtyMaster::sender_line_mismatch(int baud, int stop_bits) const {
  if (fd_ < 0) return std::nullopt;
  termios tio{};
  if (::tcgetattr(fd_, &tio) != 0) return std::nullopt;
  const speed_t sender = ::cfgetospeed(&tio);
  if (sender != termios_speed_for(baud)) {
    int sender_baud = 0;
    for (const auto& [rate, constant] : kSpeeds)
      if (constant == sender) sender_baud = rate;
    return "the sender's line runs at " + (sender_baud ? std::to_string(sender_baud) : std::string("another rate")) +
           " baud, the interface at " + std::to_string(baud);
  }
  const int sender_stop_bits = (tio.c_cflag & CSTOPB) ? 2 : 1;
  if (sender_stop_bits != stop_bits)
    return "the sender's line has " + std::to_string(sender_stop_bits) + " stop bits, the interface " +
           std::to_string(stop_bits);
  return std::nullopt;
}

bool PtyMaster::sender_obeys_xoff(unsigned char xoff_char) const {
  if (fd_ < 0) return false;
  termios tio{};
  if (::tcgetattr(fd_, &tio) != 0) return false;
  return (tio.c_iflag & IXON) != 0 && tio.c_cc[VSTOP] == xoff_char;
}

}  // namespace simulator
