// `spiraldnc bench plan`: its usage errors (the figures are checked by the pipeline's own tests).
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <string>

#include "support/temp_dir.h"

namespace {

using test_support::run_command;
using test_support::spiraldnc_binary;

// `bench plan ARGS` on a small dome exits 2 with one line of error that contains `needle`.
void expect_usage_error(const std::string& args, const std::string& needle) {
  const auto r = run_command(spiraldnc_binary() + " -q bench plan --cells 20 " + args);
  EXPECT_EQ(r.exit_code, 2) << args << ": " << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
  EXPECT_NE(r.err.find(needle), std::string::npos) << args << ": " << r.err;
}

TEST(PlanBench, RingsOutsideSpiralExactExitTwoWithOneLine) {
  for (const char* args : {"--rings --mode paper", "--rings --strategy parallel"})
    expect_usage_error(args, "--rings needs");
}

// A negative stock, and one whose approach height is not below the bench's safe height (10 mm over the part).
TEST(PlanBench, BadStockExitsTwoWithOneLineNamingTheFlag) {
  for (const char* args : {"--stock -1", "--stock 9.5"}) expect_usage_error(args, "--stock");
  EXPECT_EQ(run_command(spiraldnc_binary() + " -q bench plan --cells 20 --stock 0.5").exit_code, 0);
}

TEST(PlanBench, UnknownCurvatureMeasureExitsTwoWithOneLineNamingIt) {
  expect_usage_error("--curvature gauss", "'gauss'");
}

// The curvature measure is the spiral's: the parallel line has no such key (as the plan report), the spiral
// names the measure it was planned with.
TEST(PlanBench, OnlyTheSpiralLineNamesItsCurvatureMeasure) {
  const auto spiral = run_command(spiraldnc_binary() + " -q bench plan --cells 20 --curvature mean");
  ASSERT_EQ(spiral.exit_code, 0) << spiral.err;
  EXPECT_EQ(nlohmann::json::parse(spiral.out).value("curvature", ""), "mean") << spiral.out;
  const auto parallel = run_command(spiraldnc_binary() + " -q bench plan --cells 20 --strategy parallel");
  ASSERT_EQ(parallel.exit_code, 0) << parallel.err;
  EXPECT_FALSE(nlohmann::json::parse(parallel.out).contains("curvature")) << parallel.out;
}

}  // namespace
