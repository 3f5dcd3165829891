// Each alarm of config/alarms.toml raised by the simulator process, with its block.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "simulator/session/sim_test_env.h"
#include "support/pty_sim.h"
#include "support/temp_dir.h"

namespace {

using test_support::PtySender;
using test_support::SimProcess;
using test_support::TempDir;

constexpr char kEot = 0x1A;

std::string str(const std::filesystem::path& p) { return p.string(); }

// Replaces line `line` (1-based) of `program` with `text`.
std::string with_line(std::string program, std::size_t line, const std::string& text) {
  std::size_t start = 0;
  for (std::size_t i = 1; i < line; ++i) start = program.find('\n', start) + 1;
  const std::size_t end = program.find('\n', start);
  return program.replace(start, end - start, text);
}

struct Outcome {
  int exit_code;
  nlohmann::json report;
  std::vector<sim_test::TraceRow> trace;
};

Outcome run(const std::string& bytes, std::vector<std::string> extra = {}) {
  TempDir dir;
  const auto report = dir.path() / "report.json", trace = dir.path() / "trace.csv";
  std::vector<std::string> args = {"--once",   "--baud",    "115200",  "--speed", "50",
                                   "--report", str(report), "--trace", str(trace)};
  args.insert(args.end(), extra.begin(), extra.end());
  SimProcess sim(args);
  PtySender sender(sim.port(), true);
  sender.write_all(bytes, 3);
  sender.close();  // a sender closes the port when done
  const int code = sim.wait(20);
  return {code, sim_test::read_report(str(report)), sim_test::read_trace(str(trace))};
}

TEST(SimAlarms, SyntaxErrorStopsAtTheRightBlockWithTheParsersReason) {
  const std::string program = with_line(test_support::make_test_program(40, 1.0, 3000), 20, "X5 Q7 Y2");
  const auto o = run(program + kEot);
  EXPECT_EQ(o.exit_code, 1);
  EXPECT_EQ(o.report["state"], "alarm");
  ASSERT_EQ(o.report["alarms"].size(), 1u);
  const auto& a = o.report["alarms"][0];
  EXPECT_EQ(a["number"], 12080);
  EXPECT_EQ(a["block"], 20);
  EXPECT_EQ(a["reason"].get<std::string>().rfind("20:", 0), 0u) << a["reason"];
  ASSERT_FALSE(o.trace.empty());
  EXPECT_EQ(o.trace.back().block, 19u) << "blocks up to the bad one ran, none after";
}

TEST(SimAlarms, EndOfTransmissionWithoutM30) {
  std::string program = test_support::make_test_program(10, 1.0, 3000);
  program.resize(program.rfind("M30"));
  const auto o = run(program + kEot);
  EXPECT_EQ(o.exit_code, 1);
  ASSERT_EQ(o.report["alarms"].size(), 1u);
  EXPECT_EQ(o.report["alarms"][0]["number"], 14000);
  EXPECT_EQ(o.report["motion_blocks"], 13) << "everything before the end ran";
}

TEST(SimAlarms, SenderHangingUpBeforeM30IsAnEndOfFile) {
  std::string program = test_support::make_test_program(10, 1.0, 3000);
  program.resize(program.rfind("M5"));
  const auto o = run(program);  // no EOT: the sender closes the port
  EXPECT_EQ(o.exit_code, 1);
  ASSERT_EQ(o.report["alarms"].size(), 1u);
  EXPECT_EQ(o.report["alarms"][0]["kind"], "end_of_file");
}

TEST(SimAlarms, AxisLimitExceeded) {
  const std::string program = with_line(test_support::make_test_program(40, 1.0, 3000), 15, "X400");
  const auto o = run(program + kEot);
  EXPECT_EQ(o.exit_code, 1);
  ASSERT_EQ(o.report["alarms"].size(), 1u);
  EXPECT_EQ(o.report["alarms"][0]["number"], 10720);
  EXPECT_EQ(o.report["alarms"][0]["block"], 15);
  EXPECT_NE(o.report["alarms"][0]["reason"].get<std::string>().find("X=400"), std::string::npos);
  EXPECT_LT(o.report["position_mm"]["x"].get<double>(), 300.0);
}

TEST(SimAlarms, DataTimeoutWhileRunning) {
  TempDir dir;
  const std::string machine = sim_test::machine_profile(dir, 4096, 120, 1024, 0.5);
  const auto report = dir.path() / "report.json";
  SimProcess sim({"--once", "--profile", machine, "--baud", "115200", "--speed", "1", "--report", str(report)});
  PtySender sender(sim.port(), true);
  const std::string program = test_support::make_test_program(10, 1.0, 3000);
  sender.write_all(program.substr(0, program.find("X3")));  // then silence, port still open
  EXPECT_EQ(sim.wait(10), 1);
  const auto r = sim_test::read_report(str(report));
  ASSERT_EQ(r["alarms"].size(), 1u);
  EXPECT_EQ(r["alarms"][0]["number"], 15150);
  EXPECT_GE(r["starvation"]["total_dwell_s"].get<double>(), 0.5);
}

// A streamer whose line runs at another baud than the control's interface: what a UART gives, framing
// errors and the control's line alarm at once, not a silent stall.
TEST(SimAlarms, ASenderAtAnotherBaudRaisesTheLineAlarm) {
  TempDir dir;
  const auto report = dir.path() / "report.json";
  const std::string program = dir.write("FAST.MPF", test_support::make_test_program(200, 1.0, 3000)).string();
  SimProcess sim({"--once", "--baud", "19200", "--speed", "50", "--report", str(report)});
  const auto start = std::chrono::steady_clock::now();
  const auto streamed = test_support::run_command(test_support::spiraldnc_binary() + " stream " + program + " --port " +
                                                  sim.port() + " --baud 115200 --progress none");
  sim.wait(20);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const auto state = sim_test::read_report(str(report));
  ASSERT_FALSE(state["alarms"].empty()) << state.dump() << streamed.err;
  const auto& alarm = state["alarms"][0];
  EXPECT_EQ(alarm["kind"], "line_error");
  EXPECT_EQ(alarm["number"], 15170);
  EXPECT_NE(alarm["reason"].get<std::string>().find("115200 baud, the interface at 19200"), std::string::npos)
      << alarm["reason"];
  EXPECT_EQ(state["motion_blocks"], 0);
  EXPECT_EQ(streamed.err.find("made no progress"), std::string::npos) << streamed.err;
  EXPECT_LT(seconds, 9.0) << streamed.err;
}

}  // namespace
