// `spiraldnc bench refine`: one JSON line whose figures meet the interval, and its usage errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "support/temp_dir.h"

namespace {

using test_support::run_command;
using test_support::spiraldnc_binary;

TEST(RefineBench, PrintsOneJsonLineWithStatsWithinTheInterval) {
  for (const char* mode : {"paper", "exact"}) {
    const auto r = run_command(spiraldnc_binary() + " -q bench refine --triangles 2000 --scallop 0.05 --mode " + mode);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    ASSERT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
    const auto figures = nlohmann::json::parse(r.out);
    EXPECT_EQ(figures["mode"], mode);
    EXPECT_GE(figures["triangles_in"].get<int>(), 1900);
    EXPECT_GT(figures["offset_vertices"].get<int>(), 1000);  // 2.2 mm cells are split towards L ~ 1.26 mm
    EXPECT_GT(figures["vertices_added"].get<int>(), 0);
    EXPECT_LE(figures["max_edge_over_interval"].get<double>(), 1.0);
    EXPECT_GT(figures["peak_memory_mb"].get<double>(), 0);
    EXPECT_GE(figures["stage_cpu_s"].get<double>(), 0);
  }
}

TEST(RefineBench, BadValuesExitTwoWithOneLine) {
  for (const char* args : {"--scallop 5", "--radius -1", "--mode fast", "--model eq9", "--triangles 1", "--span 0",
                           "--triangles 20000 --vertex-limit 100"}) {
    const auto r = run_command(spiraldnc_binary() + " -q bench refine " + args);
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
  }
}

}  // namespace
