#include "dnc/port/serial_line.h"

#include <gtest/gtest.h>
#include <termios.h>

#include "common/error.h"
#include "dnc/support/pty_controller.h"
#include "support/temp_dir.h"

namespace dnc {
namespace {

common::PortProfile profile(common::Handshake h) {
  common::PortProfile p = common::default_port_profile();
  p.baud = 115200;
  p.handshake = h;
  return p;
}

termios read_back(const SerialLine& line) {
  termios tio{};
  EXPECT_EQ(::tcgetattr(line.fd(), &tio), 0);
  return tio;
}

TEST(SerialLine, NotATtyIsAClearInputError) {
  test_support::TempDir dir;
  const auto file = dir.write("not-a-port", "x");
  try {
    SerialLine line(file.string(), profile(common::Handshake::XonXoff));
    FAIL();
  } catch (const common::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not a tty"), std::string::npos) << e.what();
  }
  EXPECT_THROW(SerialLine("/dev/null", profile(common::Handshake::XonXoff)), common::InputError);
  EXPECT_THROW(SerialLine((dir.path() / "missing").string(), profile(common::Handshake::XonXoff)), common::InputError);
}

TEST(SerialLine, SecondOpenOfTheSamePortIsRefused) {
  dnc_test::PtyController controller({});
  SerialLine first(controller.port(), profile(common::Handshake::XonXoff));
  try {
    SerialLine second(controller.port(), profile(common::Handshake::XonXoff));
    FAIL() << "two jobs share a port";
  } catch (const common::RuntimeError& e) {
    EXPECT_NE(std::string(e.what()).find("in use by another job"), std::string::npos) << e.what();
  }
}

TEST(SerialLine, PortIsFreeAgainAfterClose) {
  dnc_test::PtyController controller({});
  { SerialLine first(controller.port(), profile(common::Handshake::XonXoff)); }
  EXPECT_NO_THROW(SerialLine(controller.port(), profile(common::Handshake::XonXoff)));
}

TEST(SerialLine, RtsCtsSetsCrtsctsAndNoSoftwareFlowControl) {
  dnc_test::PtyController controller({});
  SerialLine line(controller.port(), profile(common::Handshake::RtsCts));
  const termios tio = read_back(line);
  EXPECT_TRUE(tio.c_cflag & CRTSCTS);
  EXPECT_FALSE(tio.c_iflag & (IXON | IXOFF));
  EXPECT_FALSE(line.has_modem_lines());  // a pty answers ENOTTY to the modem-line calls
  EXPECT_EQ(cfgetospeed(&tio), static_cast<speed_t>(B115200));
}

TEST(SerialLine, XonXoffIsHandledInUserSpaceInRawMode) {
  dnc_test::PtyController controller({});
  common::PortProfile p = profile(common::Handshake::XonXoff);
  p.baud = 9600;
  p.stop_bits = 2;
  SerialLine line(controller.port(), p);
  const termios tio = read_back(line);
  EXPECT_FALSE(tio.c_cflag & CRTSCTS);
  EXPECT_FALSE(tio.c_iflag & (IXON | IXOFF | IXANY));  // DC1/DC3 must reach the streamer
  EXPECT_FALSE(tio.c_lflag & (ICANON | ECHO | ISIG));  // raw
  EXPECT_FALSE(tio.c_oflag & OPOST);
  EXPECT_TRUE(tio.c_cflag & CSTOPB);
  EXPECT_EQ(cfgetospeed(&tio), static_cast<speed_t>(B9600));
  EXPECT_TRUE(line.has_modem_lines());  // never asked: modem-line calls only for rtscts
}

}  // namespace
}  // namespace dnc
