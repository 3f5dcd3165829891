// `spiraldnc bench sim`: a generated program through the simulator, started as its own process beyond any
// real line rate; one JSON line with what it received and what it used.
#include <gtest/gtest.h>

#include <algorithm>

#include <nlohmann/json.hpp>

#include "support/temp_dir.h"

namespace {

using test_support::run_command;
using test_support::spiraldnc_binary;

TEST(SimBench, ReceivesTheWholeProgramAndReportsTheSimulatorsUse) {
  const auto r = run_command(spiraldnc_binary() + " -q bench sim --megabytes 1 --mode receive");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["bytes_received"], j["program_bytes"]);
  EXPECT_GE(j["program_bytes"].get<double>(), 1e6);
  EXPECT_EQ(j["sim_exit"], 0);
  EXPECT_EQ(j["overflows"], 0);
  EXPECT_FALSE(j["line_lost"].get<bool>());
  EXPECT_GT(j["sim_peak_rss_kb"].get<long>(), 0);
}

// The rate check the bench steps around is the simulator's own: a rate no 802D offers is refused there.
TEST(SimBench, TheSimulatorAloneStillRefusesARateNo802DOffers) {
  const auto r = run_command(spiraldnc_binary() + " sim --once --baud 100000000");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("the 802D offers"), std::string::npos) << r.err;
}

// --any-baud lifts only the 802D's list of rates: a rate that is no rate at all stays one line and exit 2.
TEST(SimBench, AnyBaudStillRefusesARateOfZeroOrBelow) {
  for (const char* baud : {"0", "-9600"}) {
    const auto r = run_command(spiraldnc_binary() + " sim --once --any-baud --baud " + baud);
    EXPECT_EQ(r.exit_code, 2) << baud;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << baud << ": " << r.err;
    EXPECT_NE(r.err.find("--baud"), std::string::npos) << r.err;
  }
}

}  // namespace
