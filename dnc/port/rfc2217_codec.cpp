#include "dnc/port/rfc2217_codec.h"

namespace dnc {
namespace {

constexpr unsigned char kIac = 255, kDont = 254, kDo = 253, kWont = 252, kWill = 251, kSb = 250, kSe = 240;
constexpr unsigned char kBinary = 0, kSga = 3, kComPort = 44;
// COM-PORT-OPTION commands, client to server; the server answers with the same code + 100.
constexpr unsigned char kSetBaud = 1, kSetDataSize = 2, kSetParity = 3, kSetStopSize = 4, kSetControl = 5;
constexpr unsigned char kNotifyLineState = 6, kNotifyModemState = 7, kLineStateMask = 10, kModemStateMask = 11;
constexpr unsigned char kServer = 100;

std::string command(unsigned char verb, unsigned char option) {
  return {static_cast<char>(kIac), static_cast<char>(verb), static_cast<char>(option)};
}

std::string sub(unsigned char code, const std::string& value) {
  std::string s{static_cast<char>(kIac), static_cast<char>(kSb), static_cast<char>(kComPort), static_cast<char>(code)};
  for (char c : value) {
    s.push_back(c);
    if (static_cast<unsigned char>(c) == kIac) s.push_back(c);  // IAC in a value is doubled
  }
  s.push_back(static_cast<char>(kIac));
  s.push_back(static_cast<char>(kSe));
  return s;
}

std::string byte(unsigned v) { return std::string(1, static_cast<char>(v)); }

bool accepted(unsigned char option) { return option == kBinary || option == kSga || option == kComPort; }

}  // namespace

std::string Rfc2217Codec::opening() {
  we_[kComPort] = true;
  return command(kWill, kComPort);
}

Rfc2217Settings Rfc2217Codec::expected(const common::PortProfile& p) {
  Rfc2217Settings s;
  s.baud = static_cast<std::uint32_t>(p.baud);
  s.data_bits = static_cast<std::uint8_t>(p.data_bits);
  s.parity = p.parity == common::Parity::Odd ? 2 : p.parity == common::Parity::Even ? 3 : 1;
  s.stop_bits = p.stop_bits == 2 ? 2 : 1;
  s.control = p.handshake == common::Handshake::RtsCts ? 3 : 1;  // XON/XOFF stays ours: the server passes it
  return s;
}

std::string Rfc2217Codec::line_settings(const common::PortProfile& p) {
  const Rfc2217Settings s = expected(p);
  const std::uint32_t b = *s.baud;
  const std::string baud{static_cast<char>(b >> 24), static_cast<char>(b >> 16), static_cast<char>(b >> 8),
                         static_cast<char>(b)};
  return sub(kSetBaud, baud) + sub(kSetDataSize, byte(*s.data_bits)) + sub(kSetParity, byte(*s.parity)) +
         sub(kSetStopSize, byte(*s.stop_bits)) + sub(kSetControl, byte(*s.control)) +
         sub(kLineStateMask, byte(0x1E)) +  // overrun, parity, framing errors, break
         sub(kModemStateMask, byte(0xF0));  // CD, RI, DSR, CTS
}

void Rfc2217Codec::decode(const char* in, std::size_t n, std::string& data, std::string& replies) {
  for (std::size_t i = 0; i < n; ++i) {
    const auto c = static_cast<unsigned char>(in[i]);
    switch (mode_) {
      case Mode::Data:
        if (c == kIac)
          mode_ = Mode::Iac;
        else
          data.push_back(static_cast<char>(c));
        break;
      case Mode::Iac:
        if (c == kIac) {
          data.push_back(static_cast<char>(c));
          mode_ = Mode::Data;
        } else if (c == kSb) {
          sub_.clear();
          mode_ = Mode::Sub;
        } else if (c >= kWill && c <= kDont) {
          command_ = c;
          mode_ = Mode::Option;
        } else {
          mode_ = Mode::Data;  // NOP, GA, ...: nothing to do
        }
        break;
      case Mode::Option:
        option(command_, c, replies);
        mode_ = Mode::Data;
        break;
      case Mode::Sub:
        if (c == kIac)
          mode_ = Mode::SubIac;
        else
          sub_.push_back(static_cast<char>(c));
        break;
      case Mode::SubIac:
        if (c == kIac) {
          sub_.push_back(static_cast<char>(c));
          mode_ = Mode::Sub;
        } else {  // SE (or a broken sequence): the subnegotiation ends
          subnegotiation();
          mode_ = Mode::Data;
        }
        break;
    }
  }
}

// Answers only changes of state, so two sides that agree never loop.
void Rfc2217Codec::option(unsigned char verb, unsigned char opt, std::string& replies) {
  if (verb == kWill || verb == kWont) {
    const bool on = verb == kWill && accepted(opt);
    if (verb == kWill && !accepted(opt))
      replies += command(kDont, opt);
    else if (they_[opt] != on)
      replies += command(on ? kDo : kDont, opt);
    they_[opt] = on;
  } else {
    const bool on = verb == kDo && accepted(opt);
    if (verb == kDo && !accepted(opt))
      replies += command(kWont, opt);
    else if (we_[opt] != on)
      replies += command(on ? kWill : kWont, opt);
    we_[opt] = on;
  }
}

void Rfc2217Codec::subnegotiation() {
  if (sub_.size() < 3 || static_cast<unsigned char>(sub_[0]) != kComPort) return;
  const auto code = static_cast<unsigned char>(sub_[1]);
  const auto v = [&](std::size_t k) { return static_cast<std::uint8_t>(sub_[2 + k]); };
  switch (code) {
    case kServer + kSetBaud:
      if (sub_.size() >= 6) confirmed_.baud = (std::uint32_t{v(0)} << 24) | (v(1) << 16) | (v(2) << 8) | v(3);
      break;
    case kServer + kSetDataSize:
      confirmed_.data_bits = v(0);
      break;
    case kServer + kSetParity:
      confirmed_.parity = v(0);
      break;
    case kServer + kSetStopSize:
      confirmed_.stop_bits = v(0);
      break;
    case kServer + kSetControl:
      confirmed_.control = v(0);
      break;
    case kServer + kNotifyLineState:
      line_state_ = v(0);
      break;
    case kServer + kNotifyModemState:
      modem_state_ = v(0);
      break;
    default:
      break;
  }
}

}  // namespace dnc
