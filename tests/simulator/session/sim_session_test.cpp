// The simulator as a separate process on a real pty, driven by senders in the test: the acceptance tests of
// The session: program executed whole, trace, overflow, starvation, alarms, syntax error block, coreutils sender.
#include "simulator/session/sim_session.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <thread>

#include "simulator/session/sim_test_env.h"
#include "support/pty_sim.h"
#include "support/temp_dir.h"

namespace {

using test_support::make_test_program;
using test_support::PtySender;
using test_support::SimProcess;
using test_support::TempDir;

constexpr char kEot = 0x1A;

std::string str(const std::filesystem::path& p) { return p.string(); }

TEST(SimSession, ProgramSentCorrectlyIsReceivedWholeAndTheTraceMatchesItsMoves) {
  TempDir dir;
  const std::string program = make_test_program(200, 0.5, 3000);
  const auto report = dir.path() / "report.json", trace = dir.path() / "trace.csv";
  SimProcess sim({"--once", "--baud", "115200", "--speed", "20", "--trace", str(trace), "--report", str(report)});
  PtySender sender(sim.port(), true);
  const auto sent = sender.write_all(program + kEot);
  EXPECT_FALSE(sent.line_lost);
  ASSERT_EQ(sim.wait(20), 0) << sim.stderr_text();
  const auto r = sim_test::read_report(str(report));
  EXPECT_EQ(r["state"], "done");
  EXPECT_EQ(r["bytes_received"], program.size() + 1);
  EXPECT_EQ(r["overflows"], 0);
  EXPECT_TRUE(r["alarms"].empty());
  EXPECT_TRUE(r["program_end_seen"].get<bool>());
  const auto expected = sim_test::program_moves(program);
  const auto rows = sim_test::read_trace(str(trace));
  ASSERT_EQ(rows.size(), expected.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i].block, expected[i].block) << "row " << i;
    EXPECT_NEAR(rows[i].p.x, expected[i].p.x, 1e-4) << "row " << i;
    EXPECT_NEAR(rows[i].p.y, expected[i].p.y, 1e-4) << "row " << i;
    EXPECT_NEAR(rows[i].p.z, expected[i].p.z, 1e-4) << "row " << i;
    EXPECT_NEAR(rows[i].feed, expected[i].feed, 0.05) << "row " << i;
  }
  EXPECT_NEAR(r["position_mm"]["z"].get<double>(), 10.0, 1e-9);
}

TEST(SimSession, CoreutilsSenderWithKernelIxonIsReceivedWholeWithoutOverflow) {
  TempDir dir;
  // A 512-byte buffer and execution slower than the line: the control must hold the sender many times.
  const std::string machine = sim_test::machine_profile(dir, 512, 64, 256, 30);
  const std::string program = make_test_program(400, 1.0, 6000);
  const auto file = dir.write("prog.mpf", program);
  const auto report = dir.path() / "report.json", trace = dir.path() / "trace.csv";
  SimProcess sim({"--once", "--profile", machine, "--baud", "115200", "--speed", "5", "--trace", str(trace), "--report",
                  str(report)});
  const std::string cmd = "stty -F " + sim.port() + " raw ixon && cat " + str(file) + " > " + sim.port() +
                          " && printf '\\032' > " + sim.port();
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  ASSERT_EQ(sim.wait(30), 0) << sim.stderr_text();
  const auto r = sim_test::read_report(str(report));
  EXPECT_EQ(r["state"], "done");
  EXPECT_EQ(r["bytes_received"], program.size() + 1);
  EXPECT_GT(r["xoff_sent"].get<int>(), 3) << "the buffer never filled: the test proves nothing";
  EXPECT_EQ(r["overflows"], 0);
  EXPECT_EQ(r["bytes_after_xoff_max"], 0) << "the sender's kernel queue must be held at our XOFF";
  EXPECT_TRUE(r["alarms"].empty());
  EXPECT_EQ(sim_test::read_trace(str(trace)).size(), sim_test::program_moves(program).size());
}

TEST(SimSession, SenderIgnoringXoffCausesTheOverflowAlarm) {
  TempDir dir;
  const std::string machine = sim_test::machine_profile(dir, 512, 64, 256, 30);
  const auto report = dir.path() / "report.json";
  SimProcess sim({"--once", "--profile", machine, "--baud", "115200", "--speed", "1", "--report", str(report)});
  PtySender sender(sim.port(), false);  // no IXON: the kernel does not stop it, and it does not listen
  sender.write_all(make_test_program(400, 1.0, 600) + kEot, 3);
  EXPECT_EQ(sim.wait(20), 1);
  const auto r = sim_test::read_report(str(report));
  EXPECT_EQ(r["state"], "alarm");
  EXPECT_EQ(r["overflows"], 1);
  ASSERT_EQ(r["alarms"].size(), 1u);
  EXPECT_EQ(r["alarms"][0]["number"], 15160);
  EXPECT_EQ(r["alarms"][0]["kind"], "buffer_overflow");
  // Every byte from the XOFF falling due to the overflow is counted: as the sender's overrun, or (those the
  // line delivered in the tick before our XOFF left) as our own lateness.
  EXPECT_GE(r["bytes_after_xoff_max"].get<int>() + r["bytes_before_xoff_left_total"].get<int>(), 64 - 1)
      << "overflow must come after XOFF was sent";
  EXPECT_EQ(r["buffer"]["max_level_bytes"], 512);
}

// Sends `program` in two halves with `pause_s` between them (kernel IXON sender).
nlohmann::json run_with_pause(double pause_s) {
  TempDir dir;
  const std::string program = make_test_program(60, 10.0, 6000);  // 0.1 s per block, 10 ms at --speed 10
  const auto report = dir.path() / "report.json";
  // Axes at the profile's highest acceleration: the square spiral's corners cost no time, so the half
  // buffered before the pause runs for the 3 s its feeds say.
  const std::string machine = test_support::bundled_profile_with(dir, "machines/siemens-802d.toml",
                                                                 {{"accel_x_mm_per_s2", "1000000.0"},
                                                                  {"accel_y_mm_per_s2", "1000000.0"},
                                                                  {"accel_z_mm_per_s2", "1000000.0"},
                                                                  {"corner_jump_ms", "1000.0"}},
                                                                 "machine.toml");
  SimProcess sim({"--once", "--baud", "115200", "--speed", "10", "--profile", machine, "--report", str(report)});
  PtySender sender(sim.port(), true);
  const std::size_t half = program.find("\n", program.size() / 2) + 1;
  sender.write_all(program.substr(0, half));
  std::this_thread::sleep_for(std::chrono::duration<double>(pause_s));
  sender.write_all(program.substr(half) + kEot);
  EXPECT_EQ(sim.wait(20), 0) << sim.stderr_text();
  return sim_test::read_report(str(report));
}

TEST(SimSession, StarvationIsDetectedWhenTheSenderPauses) {
  const auto steady = run_with_pause(0);
  EXPECT_EQ(steady["starvation"]["count"], 0) << "a line faster than the cut must not starve";
  const auto paused = run_with_pause(0.8);  // 8 s simulated; about 3 s of blocks were buffered
  ASSERT_EQ(paused["starvation"]["count"], 1);
  const double dwell = paused["starvation"]["total_dwell_s"];
  EXPECT_GT(dwell, 3.0);
  EXPECT_LT(dwell, 7.5);
  const auto& event = paused["starvation"]["events"][0];
  EXPECT_GT(event["block"].get<int>(), 10);
  EXPECT_NEAR(event["position_mm"]["z"].get<double>(), 0.0, 1e-9) << "starved while cutting, at Z0";
  EXPECT_EQ(paused["state"], "done");
}

}  // namespace

namespace {

// A resumed job starts on a control whose axes stand where the interrupted send left them: the first
// retract of the re-entry must go straight up from there, not from the origin.
TEST(SimSession, StartOptionPlacesTheToolTipAtPowerOn) {
  TempDir dir;
  const auto trace = dir.path() / "trace.csv", report = dir.path() / "report.json";
  const std::string program = "%_N_START_MPF\n;$PATH=/_N_MPF_DIR\nG90 G17 G71 G94\nG0 Z10\nG91 G1 X1 F500\nM30\n";
  SimProcess sim({"--once", "--baud", "115200", "--speed", "50", "--start", "5,6,-1", "--trace", str(trace), "--report",
                  str(report)});
  PtySender sender(sim.port(), true);
  EXPECT_FALSE(sender.write_all(program + kEot).line_lost);
  ASSERT_EQ(sim.wait(20), 0) << sim.stderr_text();
  const auto rows = sim_test::read_trace(str(trace));
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_NEAR(rows[0].p.x, 5.0, 1e-9);
  EXPECT_NEAR(rows[0].p.y, 6.0, 1e-9);
  EXPECT_NEAR(rows[0].p.z, 10.0, 1e-9);
  EXPECT_NEAR(rows[1].p.x, 6.0, 1e-9);  // incremental X from the start position
}

TEST(SimSession, BadStartOptionIsRejected) {
  const auto r = test_support::run_command(test_support::spiraldnc_binary() + " sim --start 1,2");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--start '1,2'"), std::string::npos) << r.err;
}

}  // namespace
