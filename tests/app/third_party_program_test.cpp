// A program as a CAM system's Sinumerik post writes it, with the words of the 802D dialect we do not write
// ourselves, and two subprograms sent along before it (one calls the other): post --check and stream --check strict
// accept it, and the simulator (its own process, on a pty) executes it to the end point an independent reader
// (tests/support/interpret_802d.py) computes.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "support/pty_sim.h"
#include "support/temp_dir.h"

namespace {

const char* kProgram =
    "%_N_STEP_SPF\n"
    ";$PATH=/_N_SPF_DIR\n"
    "N10 G91 G1 X2 Y1\n"
    "N20 G90\n"
    "N30 RET\n"
    "%L7_SPF\n"
    "N10 STEP P2\n"
    "N20 M17\n"
    "%FINISH_MPF\n"
    ";$PATH=/_N_MPF_DIR\n"
    "N10 G90 G17 G71 G94 G40 G450\n"
    "N20 T1 D1\n"
    "N30 M6\n"
    "N40 S8000 M3 M8\n"
    "N50 G64 SOFT\n"
    "N60 MSG(\"FINISHING; SIDE A\")\n"
    "N70 G0 X0 Y0 Z5\n"
    "N80 G1 Z0 F300 ; plunge\n"
    "N90 G41 X10 F1500\n"
    "N100 G9 Y10\n"
    "/N120 M0\n"
    ":130 G641 ADIS=.02 ADISPOS=.05 X0\n"
    "N135 G601 G2 X10 Y10 CR=5\n"
    "N140 G4 S100\n"
    "N145 G4 F0.5\n"
    "N150 R1=2.5 R2=R1*4 R3=SQRT(POT(3)+POT(4))\n"
    "N160 G1 X=R2 Y=-R1 Z=R3-6 F=R1*200\n"
    "N170 G91 X=R3*COS(60) Y2\n"
    "N175 L7 P2\n"
    "N180 G90 G40 G60 G0 Z50\n"
    "N190 MSG()\n"
    "N200 M9 M5\n"
    "N210 BRISK M7\n"
    "N220 M30\n";

TEST(ThirdPartyProgram, IsAcceptedAndRunsToTheEndPointAnIndependentReaderFinds) {
  test_support::TempDir dir;
  const auto program = dir.path() / "finish.mpf";
  std::ofstream(program) << kProgram;
  const auto check = test_support::run_command(test_support::spiraldnc_binary() + " post --check " + program.string());
  ASSERT_EQ(check.exit_code, 0) << check.out << check.err;

  const auto report = dir.path() / "sim.json";
  test_support::SimProcess sim({"--once", "--baud", "115200", "--speed", "50", "--report", report.string()});
  const auto streamed =
      test_support::run_command(test_support::spiraldnc_binary() + " stream " + program.string() + " --port " +
                                sim.port() + " --baud 115200 --check strict --progress none");
  ASSERT_EQ(streamed.exit_code, 0) << streamed.err;
  ASSERT_EQ(sim.wait(30), 0) << sim.stderr_text();
  std::ifstream in(report);
  const auto state = nlohmann::json::parse(in);
  EXPECT_EQ(state["state"], "done");
  EXPECT_TRUE(state["alarms"].empty()) << state.dump();

  const auto reader = test_support::run_command("/usr/bin/python3 " + std::string(SPIRALDNC_SOURCE_DIR) +
                                                "/tests/support/interpret_802d.py " + program.string());
  ASSERT_EQ(reader.exit_code, 0) << reader.err;
  std::istringstream end(reader.out);
  double x = 0, y = 0, z = 0;
  end >> x >> y >> z;
  EXPECT_NEAR(x, 20.5, 1e-9) << "X=R2, G91 X=R3*COS(60), then L7 P2 runs STEP P2: four steps of X2";
  EXPECT_NEAR(state["position_mm"]["x"].get<double>(), x, 1e-3);
  EXPECT_NEAR(state["position_mm"]["y"].get<double>(), y, 1e-3);
  EXPECT_NEAR(state["position_mm"]["z"].get<double>(), z, 1e-3);
}

TEST(ThirdPartyProgram, TheStreamersRefusalNamesFileLineAndColumnAsPostDoes) {
  test_support::TempDir dir;
  const auto program = dir.path() / "bad.mpf";
  std::ofstream(program) << "%_N_BAD_MPF\nN10 G90\nN20 G1 X1 Q5 F100\nM30\n";
  const auto post = test_support::run_command(test_support::spiraldnc_binary() + " post --check " + program.string());
  const auto stream = test_support::run_command(test_support::spiraldnc_binary() + " stream " + program.string() +
                                                " --port /dev/null --check strict --progress none");
  const std::string where = program.string() + ":3:11: unknown word 'Q5'";
  EXPECT_NE((post.out + post.err).find(where), std::string::npos) << post.out << post.err;
  EXPECT_NE(stream.err.find(where), std::string::npos) << stream.err;
  EXPECT_EQ(stream.exit_code, 2);
}

}  // namespace
