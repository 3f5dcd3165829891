// The streamer over a network line, as a shop reaches a control behind a serial device server: a raw TCP
// port against the simulator listening on one (`sim --listen`), and an RFC 2217 port served by an
// independent implementation (pyserial's PortManager, tests/support/rfc2217_server.py) in front of the
// simulator's pty. The same pacing and XON/XOFF as on a tty, so the control sees at most 32 bytes after its
// XOFF and the whole program arrives; the line settings reach the serial port; the faults of a network line.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <thread>

#include "dnc/support/test_programs.h"
#include "support/profile_files.h"
#include "support/pty_sim.h"
#include "support/temp_dir.h"

namespace dnc {
namespace {

using test_support::run_command;

// The simulator's report after a program streamed to it.
nlohmann::json report_of(const std::string& path) { return nlohmann::json::parse(test_support::slurp(path)); }

// A 2 KB reload buffer, so a short program fills it several times.
std::string small_buffer_profile(const test_support::TempDir& dir) {
  return test_support::bundled_profile_with(dir, "machines/siemens-802d.toml", {{"size_bytes", "2048"}},
                                            "machine.toml");
}

// Starts the RFC 2217 server in front of `pty`; returns its pid and address.
struct Rfc2217Server {
  pid_t pid = -1;
  std::string address;
  Rfc2217Server(const std::string& pty, const test_support::TempDir& dir) {
    const std::string out = (dir.path() / "rfc2217.out").string();
    const std::string script = std::string(SPIRALDNC_SOURCE_DIR) + "/tests/support/rfc2217_server.py";
    pid = ::fork();
    if (pid == 0) {
      ::freopen(out.c_str(), "w", stdout);
      ::execl("/usr/bin/python3", "python3", script.c_str(), pty.c_str(), static_cast<char*>(nullptr));
      ::_exit(127);
    }
    for (int i = 0; i < 500 && address.empty(); ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
      const std::string text = test_support::slurp(out);
      if (text.rfind("port: ", 0) == 0 && text.find('\n') != std::string::npos)
        address = text.substr(6, text.find('\n') - 6);
    }
  }
  ~Rfc2217Server() {
    ::kill(pid, SIGTERM);
    ::waitpid(pid, nullptr, 0);
  }
};

TEST(StreamOverTcp, XoffHoldsWithin32BytesAndTheWholeProgramArrives) {
  test_support::TempDir dir;
  const std::string text = dnc_test::finishing_program(300, 20);  // ~7 KB against a 2 KB buffer
  const std::string program = dir.write("PART.MPF", text).string();
  const std::string profile = small_buffer_profile(dir);
  const std::string report = (dir.path() / "report.json").string();
  // 19200: the reaction to XOFF has 4 ms of slack within the 32 bytes (bench serve measures 38400).
  test_support::SimProcess sim({"--once", "--listen", "127.0.0.1:0", "--baud", "19200", "--speed", "4", "--report",
                                report, "--profile", profile});
  ASSERT_EQ(sim.port().rfind("tcp://127.0.0.1:", 0), 0u) << sim.port();
  const auto r = run_command(test_support::spiraldnc_binary() + " stream " + program + " --port " + sim.port() +
                             " --baud 19200 --progress none --profile " + profile);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_EQ(sim.wait(60), 0) << sim.stderr_text();
  const auto state = report_of(report);
  EXPECT_EQ(state["state"], "done");
  EXPECT_GE(state["xoff_sent"].get<int>(), 2) << "the buffer filled: the test exercised XOFF";
  EXPECT_EQ(state["overflows"].get<int>(), 0);
  EXPECT_EQ(state["bytes_received"].get<std::size_t>(), text.size() + 1);  // and the EOT
  EXPECT_LE(state["bytes_after_xoff_max"].get<int>(), 32);
}

TEST(StreamOverRfc2217, ThroughAnIndependentServerTheProgramArrivesWhole) {
  test_support::TempDir dir;
  const std::string text = dnc_test::finishing_program(300, 20);
  const std::string program = dir.write("PART.MPF", text).string();
  const std::string profile = small_buffer_profile(dir);
  const std::string report = (dir.path() / "report.json").string();
  test_support::SimProcess sim({"--once", "--baud", "19200", "--speed", "4", "--report", report, "--profile", profile});
  const Rfc2217Server server(sim.port(), dir);
  ASSERT_EQ(server.address.rfind("rfc2217://127.0.0.1:", 0), 0u) << server.address;
  const auto r = run_command(test_support::spiraldnc_binary() + " stream " + program + " --port " + server.address +
                             " --baud 19200 --progress none --profile " + profile);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_EQ(sim.wait(60), 0) << sim.stderr_text();
  const auto state = report_of(report);
  EXPECT_EQ(state["state"], "done");
  EXPECT_TRUE(state["alarms"].empty()) << state.dump();  // the server set the pty to our 19200 8N1
  EXPECT_GE(state["xoff_sent"].get<int>(), 2);
  EXPECT_EQ(state["overflows"].get<int>(), 0);
  EXPECT_EQ(state["bytes_received"].get<std::size_t>(), text.size() + 1);
}

// The baud we ask for is what the server sets on its serial port: asked for 9600 in front of a control at
// 19200, the control sees the framing errors of a wrong rate (its line alarm), as on a real cable.
TEST(StreamOverRfc2217, TheLineSettingsReachTheSerialPort) {
  test_support::TempDir dir;
  const std::string program = dir.write("PART.MPF", dnc_test::finishing_program(100, 20)).string();
  const std::string report = (dir.path() / "report.json").string();
  test_support::SimProcess sim({"--once", "--baud", "19200", "--speed", "5", "--report", report});
  const Rfc2217Server server(sim.port(), dir);
  const auto r = run_command(test_support::spiraldnc_binary() + " stream " + program + " --port " + server.address +
                             " --baud 9600 --progress none");
  EXPECT_NE(r.exit_code, 0);
  sim.wait(20);
  const auto state = report_of(report);
  ASSERT_FALSE(state["alarms"].empty()) << state.dump();
  EXPECT_EQ(state["alarms"][0]["kind"], "line_error") << state.dump();
  EXPECT_NE(state["alarms"][0]["reason"].get<std::string>().find("9600"), std::string::npos) << state.dump();
}

TEST(StreamOverTcp, ARefusedPortIsARuntimeFaultAndABadAddressAnInputError) {
  test_support::TempDir dir;
  const std::string program = dir.write("PART.MPF", dnc_test::finishing_program(20)).string();
  const auto refused = run_command(test_support::spiraldnc_binary() + " stream " + program +
                                   " --port tcp://127.0.0.1:1 --progress none");
  EXPECT_EQ(refused.exit_code, 1);
  EXPECT_NE(refused.err.find("tcp://127.0.0.1:1: cannot connect"), std::string::npos) << refused.err;
  const auto bad =
      run_command(test_support::spiraldnc_binary() + " stream " + program + " --port tcp://controller --progress none");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("tcp://controller: no host or no port"), std::string::npos) << bad.err;
  const auto sim = run_command(test_support::spiraldnc_binary() + " sim --listen 127.0.0.1 --once");
  EXPECT_EQ(sim.exit_code, 2);
  EXPECT_NE(sim.err.find("--listen 127.0.0.1: expected HOST:PORT"), std::string::npos) << sim.err;
}

}  // namespace
}  // namespace dnc
