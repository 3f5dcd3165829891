// The command-line contract: nine commands, --help on each, --version, exit codes, one-line errors.
#include <gtest/gtest.h>

#include "support/temp_dir.h"

namespace {

using test_support::run_command;
using test_support::spiraldnc_binary;

const char* const kCommands[] = {"plan", "verify", "post", "sim", "stream", "resume", "run", "dryrun", "bench"};

TEST(CommandLine, HelpListsAllNineCommands) {
  const auto r = run_command(spiraldnc_binary() + " --help");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* c : kCommands) EXPECT_NE(r.out.find(std::string("  ") + c), std::string::npos) << c;
}

TEST(CommandLine, EveryCommandHasHelp) {
  for (const char* c : kCommands) {
    const auto r = run_command(spiraldnc_binary() + " " + c + " --help");
    EXPECT_EQ(r.exit_code, 0) << c << ": " << r.err;
    EXPECT_NE(r.out.find(c), std::string::npos) << c;
  }
}

TEST(CommandLine, VersionPrintsVersion) {
  const auto r = run_command(spiraldnc_binary() + " --version");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out.rfind("spiraldnc ", 0), 0u) << r.out;
}

TEST(CommandLine, NoCommandIsUsageError) {
  const auto r = run_command(spiraldnc_binary());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

TEST(CommandLine, UnknownCommandIsUsageErrorOnOneLine) {
  const auto r = run_command(spiraldnc_binary() + " mill-it-now");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find("mill-it-now"), std::string::npos) << r.err;
}

}  // namespace
