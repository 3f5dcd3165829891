// TcpLine against a real loopback socket: the address rules, a refused connection, and bytes both ways.
// The whole streamer over TCP against the simulator is in stream_over_tcp_test.cpp.
#include "dnc/port/tcp_line.h"

#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstring>

#include "common/error.h"

namespace dnc {
namespace {

// A listening loopback socket on a free port.
struct Listener {
  int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  int port = 0;
  Listener() {
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a);
    ::listen(fd, 1);
    socklen_t len = sizeof a;
    ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
    port = ntohs(a.sin_port);
  }
  ~Listener() { ::close(fd); }
};

TEST(TcpLine, AddressesAreTcpHostPort) {
  EXPECT_EQ(parse_tcp_address("tcp://10.0.0.5:4001").host, "10.0.0.5");
  EXPECT_EQ(parse_tcp_address("tcp://moxa-3.shop:4001").port, "4001");
  EXPECT_EQ(parse_tcp_address("tcp://[::1]:4001").host, "::1");
  for (const char* bad : {"tcp://host", "tcp://:4001", "tcp://host:0", "tcp://host:70000", "tcp://host:40a1"}) {
    try {
      parse_tcp_address(bad);
      ADD_FAILURE() << "accepted " << bad;
    } catch (const common::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(open_line("rfc9999://host:1", common::PortProfile{}), common::InputError);
}

TEST(TcpLine, ARefusedConnectionIsARuntimeFaultNamingTheAddress) {
  int port = 0;
  {
    Listener gone;  // a port that was free a moment ago, now closed
    port = gone.port;
  }
  const std::string address = "tcp://127.0.0.1:" + std::to_string(port);
  try {
    TcpLine line(address, 2);
    ADD_FAILURE() << "connected to a closed port";
  } catch (const common::RuntimeError& e) {
    EXPECT_NE(std::string(e.what()).find(address + ": cannot connect"), std::string::npos) << e.what();
  }
}

TEST(TcpLine, CarriesBytesBothWaysAndReportsNothingQueuedWhenTheServerReads) {
  Listener server;
  const std::unique_ptr<Line> line = open_line("tcp://127.0.0.1:" + std::to_string(server.port), common::PortProfile{});
  EXPECT_FALSE(line->has_modem_lines());
  const int peer = ::accept(server.fd, nullptr, nullptr);
  ASSERT_GE(peer, 0);
  ASSERT_EQ(::write(line->fd(), "G1 X1\n", 6), 6);
  char got[16] = {};
  ASSERT_EQ(::read(peer, got, sizeof got), 6);
  EXPECT_STREQ(got, "G1 X1\n");
  EXPECT_EQ(line->output_queue_bytes(), 0u);
  const char xoff = 0x13;
  ASSERT_EQ(::write(peer, &xoff, 1), 1);
  char flow = 0;
  ASSERT_EQ(::read(line->fd(), &flow, 1), 1);
  EXPECT_EQ(flow, xoff);
  ::close(peer);
}

}  // namespace
}  // namespace dnc
