// `spiraldnc bench faults`, one test per fault kind: two seeded runs of the kind on the foreign program (no
// ;RESUME marks), each streamed to the simulator, interrupted, resumed as a user would and judged from the
// controller's trace. Every run must complete with no block lost, none cut again outside the restart
// overlap, none corrupted, every re-entry retracting first, and no hang or crash of spiraldnc.
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <sstream>

#include "support/temp_dir.h"

namespace {

using test_support::run_command;
using test_support::spiraldnc_binary;

struct KindCase {
  const char* kind;
  const char* fault_word;  // in the run's "fault"
  bool always_resumes;     // the fault always interrupts (noise and a size limit may not)
};

void PrintTo(const KindCase& c, std::ostream* out) { *out << c.kind; }

class FaultsBench : public ::testing::TestWithParam<KindCase> {};

TEST_P(FaultsBench, EveryRunOfTheKindResumesCleanly) {
  const KindCase c = GetParam();
  test_support::TempDir dir;
  const auto r = run_command(spiraldnc_binary() + " -q bench faults --runs 2 --seed 11 --programs foreign --kinds " +
                             c.kind + " --keep " + dir.path().string());
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  std::istringstream lines(r.out);
  std::vector<nlohmann::json> runs;
  nlohmann::json total;
  for (std::string line; std::getline(lines, line);) {
    const nlohmann::json j = nlohmann::json::parse(line);
    (j.contains("kind") ? runs.emplace_back(j) : total) = j;
  }
  ASSERT_EQ(runs.size(), 2u) << r.out;
  for (const auto& run : runs) {
    SCOPED_TRACE(run.dump());
    EXPECT_EQ(run["kind"], c.kind);
    EXPECT_NE(run["fault"].get<std::string>().find(c.fault_word), std::string::npos);
    EXPECT_TRUE(run["completed"].get<bool>());
    if (c.always_resumes) {
      EXPECT_GE(run["sends"].get<int>(), 2);
    }
    EXPECT_EQ(run["blocks_lost"], 0);
    EXPECT_EQ(run["blocks_repeated_outside_overlap"], 0);
    EXPECT_EQ(run["blocks_corrupted"], 0);
    EXPECT_EQ(run["unsafe_reentries"], 0);
    EXPECT_FALSE(run["hang"].get<bool>());
    EXPECT_FALSE(run["crash"].get<bool>());
  }
  EXPECT_EQ(total["runs"], 2);
  EXPECT_EQ(total["completed"], 2);
  EXPECT_TRUE(total["failures"].empty()) << total.dump();
}

INSTANTIATE_TEST_SUITE_P(
    Kinds, FaultsBench,
    ::testing::Values(KindCase{"line-cut", "drop-at-byte=", true}, KindCase{"reset", "reset-at-block=", true},
                      KindCase{"power-off", "power-off-at-block=", true}, KindCase{"sigkill", "SIGKILL after", true},
                      KindCase{"sigstop", "SIGSTOP after", true}, KindCase{"noise", "noise=", false},
                      KindCase{"journal-full", "journal file size limit", false},
                      KindCase{"truncated-journal", "journal cut in its last record", true},
                      KindCase{"two-faults", "during the resume", true}),
    [](const auto& info) {
      std::string name = info.param.kind;
      for (char& ch : name)
        if (ch == '-') ch = '_';
      return name;
    });

TEST(FaultsBenchOptions, BadOptionsAreOneLineAndExit2BeforeAnythingRuns) {
  for (const auto& [options, says] : std::vector<std::pair<std::string, std::string>>{
           {"--kinds line-cut,lightning", "no fault kind 'lightning'"},
           {"--baud 12345", "--baud 12345: not a standard rate"},
           {"--programs nothing", "--programs nothing: all, sample or foreign"},
           {"--runs 0", "--runs must be >= 1"},
           {"--speed 0", "--speed must be > 0"}}) {
    const auto r = run_command(spiraldnc_binary() + " -q bench faults " + options);
    EXPECT_EQ(r.exit_code, 2) << options;
    EXPECT_NE(r.err.find(says), std::string::npos) << options << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << options << ": " << r.err;
  }
}

}  // namespace
