// Each --fault of the simulator process, and the receive mode, the HMI socket, --link and signals.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <thread>

#include "simulator/session/sim_test_env.h"
#include "support/pty_sim.h"
#include "support/profile_files.h"
#include "support/temp_dir.h"

namespace {

using test_support::make_test_program;
using test_support::PtySender;
using test_support::SimProcess;
using test_support::TempDir;

constexpr char kEot = 0x1A;

std::string str(const std::filesystem::path& p) { return p.string(); }

TEST(SimFaults, DropAtByteKillsTheLineThenTheControlTimesOut) {
  TempDir dir;
  const std::string machine = sim_test::machine_profile(dir, 4096, 120, 1024, 0.3);
  const auto report = dir.path() / "report.json";
  SimProcess sim({"--once", "--profile", machine, "--baud", "115200", "--speed", "1", "--report", str(report),
                  "--fault", "drop-at-byte=300"});
  PtySender sender(sim.port(), true);
  // Far more than the pty holds: the sender must run into the dead line.
  const auto sent = sender.write_all(make_test_program(6000, 0.5, 3000) + kEot, 5);
  EXPECT_TRUE(sent.line_lost);
  EXPECT_EQ(sim.wait(10), 1);
  const auto r = sim_test::read_report(str(report));
  EXPECT_EQ(r["bytes_received"], 300);
  EXPECT_TRUE(r["line_dead"].get<bool>());
  ASSERT_EQ(r["alarms"].size(), 1u);
  EXPECT_EQ(r["alarms"][0]["kind"], "data_timeout");
}

TEST(SimFaults, ResetAtBlockClearsTheBufferAndKeepsThePosition) {
  TempDir dir;
  const auto report = dir.path() / "report.json", trace = dir.path() / "trace.csv";
  SimProcess sim({"--once", "--baud", "115200", "--speed", "50", "--report", str(report), "--trace", str(trace),
                  "--fault", "reset-at-block=20"});
  PtySender sender(sim.port(), true);
  sender.write_all(make_test_program(40, 1.0, 3000) + kEot, 3);
  EXPECT_EQ(sim.wait(10), 0);
  const auto r = sim_test::read_report(str(report));
  EXPECT_EQ(r["state"], "idle");
  EXPECT_EQ(r["resets"], 1);
  EXPECT_EQ(r["buffer"]["level_bytes"], 0);
  EXPECT_TRUE(r["alarms"].empty());
  const auto rows = sim_test::read_trace(str(trace));
  ASSERT_FALSE(rows.empty());
  EXPECT_EQ(rows.back().block, 19u);
  EXPECT_DOUBLE_EQ(r["position_mm"]["x"].get<double>(), rows.back().p.x);
  EXPECT_DOUBLE_EQ(r["position_mm"]["y"].get<double>(), rows.back().p.y);
}

TEST(SimFaults, NoiseCorruptsReceivedBytesDeterministically) {
  auto once = [](std::uint64_t seed) {
    TempDir dir;
    const auto report = dir.path() / "report.json", stored = dir.path() / "stored.mpf";
    SimProcess sim({"--once", "--mode", "receive", "--baud", "115200", "--receive-to", str(stored), "--report",
                    str(report), "--fault", "noise=0.01@seed=" + std::to_string(seed)});
    PtySender sender(sim.port(), true);
    const std::string program = make_test_program(150, 1.0, 3000);
    sender.write_all(program + kEot, 3);
    sim.wait(10);
    auto r = sim_test::read_report(str(report));
    r["stored_equal"] = test_support::slurp(str(stored)) == program;
    return r;
  };
  const auto a = once(7), b = once(7);
  EXPECT_GT(a["bytes_corrupted"].get<int>(), 0);
  EXPECT_EQ(a["bytes_corrupted"], b["bytes_corrupted"]) << "the same seed corrupts the same bytes";
  EXPECT_TRUE(!a["alarms"].empty() || !a["stored_equal"].get<bool>()) << "corruption must be visible";
}

// On a line with parity a flipped bit is a parity error the UART reports: the control raises its line alarm
// at the first one and executes nothing it received after it (no corrupted block runs).
TEST(SimFaults, NoiseOnALineWithParityRaisesTheLineAlarm) {
  TempDir dir;
  const auto report = dir.path() / "report.json", trace = dir.path() / "trace.csv";
  const std::string port =
      test_support::bundled_profile_with(dir, "ports/802d-115200.toml", {{"parity", "\"even\""}}, "port.toml");
  SimProcess sim({"--once", "--baud", "115200", "--speed", "50", "--port-profile", port, "--report", str(report),
                  "--trace", str(trace), "--fault", "noise=0.002@seed=3"});
  PtySender sender(sim.port(), true);
  sender.write_all(make_test_program(400, 1.0, 3000) + kEot, 3);
  sim.wait(10);
  const auto r = sim_test::read_report(str(report));
  ASSERT_GT(r["bytes_corrupted"].get<int>(), 0);
  ASSERT_EQ(r["alarms"].size(), 1u) << r.dump(2);
  EXPECT_EQ(r["alarms"][0]["kind"], "line_error");
  EXPECT_NE(r["alarms"][0]["reason"].get<std::string>().find("parity error"), std::string::npos) << r.dump(2);
  EXPECT_LT(r["blocks_executed"].get<int>(), 400);
}

TEST(SimFaults, HoldXoffHoldsTheSenderForTheGivenTime) {
  TempDir dir;
  const auto report = dir.path() / "report.json";
  SimProcess sim(
      {"--once", "--baud", "115200", "--speed", "20", "--report", str(report), "--fault", "hold-xoff-ms=400@block=20"});
  PtySender sender(sim.port(), false);  // a userland sender that listens for XON/XOFF itself
  const auto sent = sender.write_with_flow(make_test_program(200, 1.0, 3000) + kEot, 11000);
  EXPECT_FALSE(sent.line_lost);
  EXPECT_GE(sent.xoff_seen, 1u);
  EXPECT_GE(sent.longest_hold_s, 0.35);
  EXPECT_LT(sent.longest_hold_s, 2.0);
  EXPECT_EQ(sim.wait(10), 0) << sim.stderr_text();
  const auto r = sim_test::read_report(str(report));
  EXPECT_EQ(r["state"], "done");
  EXPECT_EQ(r["overflows"], 0);
}

TEST(SimFaults, PowerOffAtBlockKillsEverything) {
  TempDir dir;
  const auto report = dir.path() / "report.json", trace = dir.path() / "trace.csv";
  SimProcess sim({"--baud", "115200", "--speed", "50", "--report", str(report), "--trace", str(trace), "--fault",
                  "power-off-at-block=25"});
  PtySender sender(sim.port(), true);
  const auto sent = sender.write_all(make_test_program(6000, 0.5, 3000) + kEot, 5);
  EXPECT_TRUE(sent.line_lost);
  EXPECT_EQ(sim.wait(10), 1) << "power off ends the simulator even without --once";
  const auto r = sim_test::read_report(str(report));
  EXPECT_EQ(r["state"], "off");
  EXPECT_TRUE(r["line_dead"].get<bool>());
  EXPECT_EQ(sim_test::read_trace(str(trace)).back().block, 24u);
}

TEST(SimModes, ReceiveModeStoresAndChecksTheProgram) {
  TempDir dir;
  const auto report = dir.path() / "report.json", stored = dir.path() / "stored.mpf";
  SimProcess sim(
      {"--once", "--mode", "receive", "--baud", "115200", "--receive-to", str(stored), "--report", str(report)});
  PtySender sender(sim.port(), true);
  const std::string program = make_test_program(300, 1.0, 3000);
  sender.write_all(program + kEot);
  EXPECT_EQ(sim.wait(10), 0) << sim.stderr_text();
  EXPECT_EQ(test_support::slurp(str(stored)), program);
  const auto r = sim_test::read_report(str(report));
  EXPECT_EQ(r["state"], "done");
  EXPECT_EQ(r["mode"], "receive");
  EXPECT_TRUE(r["program_end_seen"].get<bool>());
  EXPECT_EQ(r["motion_blocks"], 0) << "receive mode moves nothing";
}

std::string ask(const std::string& socket_path, const std::string& request) {
  const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
  sockaddr_un addr{};
  addr.sun_family = AF_UNIX;
  std::snprintf(addr.sun_path, sizeof addr.sun_path, "%s", socket_path.c_str());
  if (::connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
    ::close(fd);
    return "";
  }
  const std::string line = request + "\n";
  (void)!::write(fd, line.data(), line.size());
  std::string reply;
  char c;
  while (::read(fd, &c, 1) == 1 && c != '\n') reply.push_back(c);
  ::close(fd);
  return reply;
}

TEST(SimHmi, ControlSocketLinkStartXonAndSigtermWriteTheReport) {
  TempDir dir;
  const auto report = dir.path() / "report.json", sock = dir.path() / "hmi.sock", link = dir.path() / "cnc1";
  const std::string port = sim_test::port_profile(dir, true);
  SimProcess sim({"--port-profile", port, "--baud", "115200", "--report", str(report), "--control", str(sock), "--link",
                  str(link)});
  ASSERT_TRUE(std::filesystem::is_symlink(link));
  EXPECT_EQ(std::filesystem::read_symlink(link).string(), sim.port());
  PtySender sender(str(link), false);
  EXPECT_NE(sender.read_for(0.7).find('\x11'), std::string::npos) << "start with XON";
  std::string reply;
  for (int i = 0; i < 50 && reply.empty(); ++i) {
    reply = ask(str(sock), "state");
    if (reply.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  const auto state = nlohmann::json::parse(reply);
  EXPECT_EQ(state["state"], "idle");
  EXPECT_EQ(state["buffer"]["capacity_bytes"], 30720);  // the bundled profile's
  EXPECT_NE(ask(str(sock), "launch missiles").find("\"error\""), std::string::npos);
  EXPECT_EQ(state["override_pct"], 100);
  EXPECT_EQ(nlohmann::json::parse(ask(str(sock), "override 55"))["override_pct"], 55);  // the operator's switch
  EXPECT_NE(ask(str(sock), "override 130").find("0 to 120"), std::string::npos);
  EXPECT_NE(ask(str(sock), "override fast").find("\"error\""), std::string::npos);
  EXPECT_EQ(nlohmann::json::parse(ask(str(sock), "state"))["override_pct"], 55);
  sim.send_signal(SIGTERM);
  EXPECT_EQ(sim.wait(5), 0);
  EXPECT_EQ(sim_test::read_report(str(report))["state"], "idle");
  EXPECT_FALSE(std::filesystem::exists(std::filesystem::symlink_status(link)));
  EXPECT_FALSE(std::filesystem::exists(sock));
}

// The operator turns the override to 0 %: the axes stand, the buffer fills, XOFF holds the line and the
// streamer waits without a timeout; turned up again, the job runs to its end with nothing lost.
TEST(SimHmi, OverrideZeroHoldsTheLineUntilTurnedUp) {
  TempDir dir;
  const auto sock = dir.path() / "hmi.sock", report = dir.path() / "report.json";
  const std::string machine = sim_test::machine_profile(dir, 4096, 120, 1024, 5);
  const std::string text = make_test_program(2500, 0.5, 1500);
  ASSERT_GT(text.size(), 4 * 4096u);
  const std::string program = dir.write("HELD.MPF", text).string();
  SimProcess sim({"--once", "--baud", "115200", "--speed", "50", "--override", "0", "--profile", machine, "--control",
                  str(sock), "--report", str(report)});
  test_support::CommandResult streamed;
  std::thread streamer([&] {
    streamed = test_support::run_command(test_support::spiraldnc_binary() + " stream " + program + " --port " +
                                         sim.port() + " --baud 115200 --profile " + machine + " --progress none");
  });
  // Held for longer than the data timeout (5 s, which only an empty buffer would trip).
  nlohmann::json state;
  for (int i = 0; i < 70; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    const std::string reply = ask(str(sock), "state");
    if (!reply.empty()) state = nlohmann::json::parse(reply);
  }
  EXPECT_EQ(state["override_pct"], 0);
  EXPECT_TRUE(state["buffer"]["xoff_in_force"].get<bool>()) << state.dump();
  EXPECT_LE(state["block"].get<int>(), 12) << "the axes stood at the first feed move";
  EXPECT_TRUE(state["alarms"].empty()) << state.dump();
  ASSERT_FALSE(ask(str(sock), "override 100").empty());
  streamer.join();
  EXPECT_EQ(streamed.exit_code, 0) << streamed.err;
  EXPECT_EQ(sim.wait(60), 0) << sim.stderr_text();
  const auto final_state = sim_test::read_report(str(report));
  EXPECT_EQ(final_state["state"], "done");
  EXPECT_EQ(final_state["overflows"], 0);
  EXPECT_TRUE(final_state["alarms"].empty()) << final_state.dump();
  EXPECT_GE(final_state["bytes_received"].get<std::size_t>(), text.size());  // the program, then the EOT
}

// NC Stop from the panel: the axes stand and XOFF holds the streamer, which waits without a timeout;
// NC Start and the job runs to its end with nothing lost.
TEST(SimHmi, CycleStopHoldsTheLineAndCycleStartFinishesTheJob) {
  TempDir dir;
  const auto sock = dir.path() / "hmi.sock", report = dir.path() / "report.json";
  const std::string machine = sim_test::machine_profile(dir, 4096, 120, 1024, 2);
  const std::string text = make_test_program(2500, 0.5, 1500);
  const std::string program = dir.write("STOPPED.MPF", text).string();
  SimProcess sim({"--once", "--baud", "115200", "--speed", "20", "--profile", machine, "--control", str(sock),
                  "--report", str(report)});
  for (int i = 0; i < 50 && !std::filesystem::exists(sock); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_FALSE(ask(str(sock), "stop").empty());
  test_support::CommandResult streamed;
  std::thread streamer([&] {
    streamed = test_support::run_command(test_support::spiraldnc_binary() + " stream " + program + " --port " +
                                         sim.port() + " --baud 115200 --profile " + machine + " --progress none");
  });
  // Stopped for longer than the data timeout (2 s, which only an empty buffer would trip).
  nlohmann::json state;
  for (int i = 0; i < 30; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    const std::string reply = ask(str(sock), "state");
    if (!reply.empty()) state = nlohmann::json::parse(reply);
  }
  EXPECT_TRUE(state["cycle_stopped"].get<bool>()) << state.dump();
  EXPECT_TRUE(state["buffer"]["xoff_in_force"].get<bool>()) << state.dump();
  EXPECT_EQ(state["motion_blocks"], 0) << "nothing ran while stopped";
  EXPECT_TRUE(state["alarms"].empty()) << state.dump();
  ASSERT_FALSE(ask(str(sock), "start").empty());
  streamer.join();
  EXPECT_EQ(streamed.exit_code, 0) << streamed.err;
  EXPECT_EQ(sim.wait(60), 0) << sim.stderr_text();
  const auto final_state = sim_test::read_report(str(report));
  EXPECT_EQ(final_state["state"], "done");
  EXPECT_TRUE(final_state["alarms"].empty()) << final_state.dump();
  EXPECT_EQ(final_state["starvation"]["count"], 0) << "the operator's stop is not a starvation";
}

}  // namespace
