#include "dnc/port/serial_line.h"

#include <vector>

#include <fcntl.h>
#include <spdlog/spdlog.h>
#include <sys/file.h>
#include <sys/ioctl.h>
#include <sys/stat.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "common/error.h"

namespace dnc {
namespace {

LibSerial::BaudRate baud_rate(int baud, const std::string& device) {
  using LibSerial::BaudRate;
  switch (baud) {
    case 300:
      return BaudRate::BAUD_300;
    case 600:
      return BaudRate::BAUD_600;
    case 1200:
      return BaudRate::BAUD_1200;
    case 2400:
      return BaudRate::BAUD_2400;
    case 4800:
      return BaudRate::BAUD_4800;
    case 9600:
      return BaudRate::BAUD_9600;
    case 19200:
      return BaudRate::BAUD_19200;
    case 38400:
      return BaudRate::BAUD_38400;
    case 57600:
      return BaudRate::BAUD_57600;
    case 115200:
      return BaudRate::BAUD_115200;
    default:
      throw common::InputError(device + ": baud " + std::to_string(baud) + " is not one of 300..115200");
  }
}

LibSerial::Parity parity(common::Parity p) {
  switch (p) {
    case common::Parity::Even:
      return LibSerial::Parity::PARITY_EVEN;
    case common::Parity::Odd:
      return LibSerial::Parity::PARITY_ODD;
    case common::Parity::None:
      break;
  }
  return LibSerial::Parity::PARITY_NONE;
}

}  // namespace

void require_tty(const std::string& device) {
  struct stat st {};
  if (::stat(device.c_str(), &st) != 0) {
    throw common::InputError(device + ": cannot open port (" + std::strerror(errno) + ")");
  }
  if (!S_ISCHR(st.st_mode)) throw common::InputError(device + ": not a tty (not a character device)");
  const int fd = ::open(device.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    if (errno == EBUSY) throw common::RuntimeError(device + " is in use by another job (TIOCEXCL)");
    throw common::InputError(device + ": cannot open port (" + std::strerror(errno) + ")");
  }
  const bool tty = ::isatty(fd) == 1;
  ::close(fd);
  if (!tty) throw common::InputError(device + ": not a tty (termios calls fail on it)");
}

SerialLine::SerialLine(const std::string& device, const common::PortProfile& profile)
    : device_(device), port_(std::make_unique<LibSerial::SerialPort>()) {
  require_tty(device);
  try {
    port_->Open(device);
  } catch (const std::exception& e) {
    throw common::RuntimeError(device + ": cannot open port (" + e.what() + ")");
  }
  lock_exclusively();
  apply_settings(profile);
}

SerialLine::~SerialLine() {
  if (!port_) return;
  try {
    if (port_->IsOpen()) port_->Close();
  } catch (const std::exception& e) {
    // After a hang-up LibSerial's Close() fails restoring the settings (EIO) and leaves the port open; its
    // destructor would throw again and terminate. Close the descriptor ourselves and let the object go.
    spdlog::debug("{}: close: {}", device_, e.what());
    ::close(port_->GetFileDescriptor());
    // Kept reachable for the rest of the process, never destroyed: a leak checker need not report it.
    static auto* const abandoned_ports = new std::vector<LibSerial::SerialPort*>;
    abandoned_ports->push_back(port_.release());
  }
}

int SerialLine::fd() const { return port_->GetFileDescriptor(); }

void SerialLine::lock_exclusively() {
  if (::ioctl(fd(), TIOCEXCL) != 0) {
    throw common::RuntimeError(device_ + ": TIOCEXCL failed (" + std::strerror(errno) + ")");
  }
  if (::flock(fd(), LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    port_->Close();
    if (err == EWOULDBLOCK) throw common::RuntimeError(device_ + " is in use by another job (locked)");
    throw common::RuntimeError(device_ + ": cannot lock port (" + std::strerror(err) + ")");
  }
}

void SerialLine::apply_settings(const common::PortProfile& profile) {
  try {
    port_->SetBaudRate(baud_rate(profile.baud, device_));
    port_->SetCharacterSize(profile.data_bits == 7 ? LibSerial::CharacterSize::CHAR_SIZE_7
                                                   : LibSerial::CharacterSize::CHAR_SIZE_8);
    port_->SetParity(parity(profile.parity));
    port_->SetStopBits(profile.stop_bits == 2 ? LibSerial::StopBits::STOP_BITS_2 : LibSerial::StopBits::STOP_BITS_1);
    port_->SetFlowControl(profile.handshake == common::Handshake::RtsCts ? LibSerial::FlowControl::FLOW_CONTROL_HARDWARE
                                                                         : LibSerial::FlowControl::FLOW_CONTROL_NONE);
  } catch (const common::InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw common::RuntimeError(device_ + ": cannot set line settings (" + e.what() + ")");
  }
  clear_software_flow_control();
  if (profile.handshake != common::Handshake::RtsCts) return;
  try {
    port_->SetRTS(true);
    port_->SetDTR(true);
  } catch (const std::exception& e) {
    if (errno != ENOTTY) throw common::RuntimeError(device_ + ": cannot raise RTS/DTR (" + e.what() + ")");
    has_modem_lines_ = false;
    spdlog::info("{}: no modem lines on this device (a pty?): RTS/CTS set in termios only", device_);
  }
}

void SerialLine::clear_software_flow_control() {
  termios tio{};
  if (::tcgetattr(fd(), &tio) != 0) {
    throw common::RuntimeError(device_ + ": tcgetattr failed (" + std::strerror(errno) + ")");
  }
  tio.c_iflag &= ~static_cast<tcflag_t>(IXON | IXOFF | IXANY);
  tio.c_cc[VMIN] = 1;
  tio.c_cc[VTIME] = 0;
  if (::tcsetattr(fd(), TCSANOW, &tio) != 0) {
    throw common::RuntimeError(device_ + ": tcsetattr failed (" + std::strerror(errno) + ")");
  }
}

std::size_t SerialLine::output_queue_bytes() const {
  int queued = 0;
  if (::ioctl(fd(), TIOCOUTQ, &queued) != 0 || queued < 0) return 0;
  return static_cast<std::size_t>(queued);
}

void SerialLine::discard_output() { ::tcflush(fd(), TCOFLUSH); }

}  // namespace dnc
