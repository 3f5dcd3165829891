// `spiraldnc sim` refuses bad usage with one line and exit status 2, before opening any pty.
#include <gtest/gtest.h>

#include "support/temp_dir.h"

namespace {

using test_support::run_command;
using test_support::spiraldnc_binary;

void expect_usage_error(const std::string& args, const std::string& mentions) {
  const auto r = run_command(spiraldnc_binary() + " sim " + args);
  EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
  EXPECT_NE(r.err.find(mentions), std::string::npos) << r.err;
  EXPECT_EQ(r.out.find("port:"), std::string::npos) << "no port is offered when the options are bad";
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

TEST(SimCommand, BadOptionsExitTwoWithOneLine) {
  expect_usage_error("--fault explode=1", "--fault 'explode=1'");
  expect_usage_error("--fault hold-xoff-ms=100", "@block=N");
  expect_usage_error("--receive-to /tmp/x.mpf", "--receive-to needs --mode receive");
  expect_usage_error("--speed 0", "--speed");
  expect_usage_error("--mode teleport", "--mode");
  expect_usage_error("--profile no-such-machine", "no-such-machine");
  // Rates the 802D does not offer: above 115200, and any non-standard one.
  expect_usage_error("--baud 230400", "the 802D offers");
  expect_usage_error("--baud 12345", "--baud 12345");
  expect_usage_error("--override 150", "--override");  // the switch turns from 0 to 120 %
}

}  // namespace
