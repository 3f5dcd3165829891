// `spiraldnc bench plan`: its usage errors (the figures are checked by the pipeline's own tests).
#include <gtest/gtest.h>

#include <algorithm>

#include "support/temp_dir.h"

namespace {

using test_support::run_command;
using test_support::spiraldnc_binary;

TEST(PlanBench, RingsOutsideSpiralExactExitTwoWithOneLine) {
  for (const char* args : {"--rings --mode paper", "--rings --strategy parallel"}) {
    const auto r = run_command(spiraldnc_binary() + " -q bench plan --cells 20 " + args);
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
    EXPECT_NE(r.err.find("--rings needs"), std::string::npos) << args << ": " << r.err;
  }
}

}  // namespace
