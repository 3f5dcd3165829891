#include "common/child_process.h"

#include <gtest/gtest.h>
#include <signal.h>

#include "common/error.h"
#include "support/pty_sim.h"
#include "support/temp_dir.h"

namespace {

TEST(ChildProcess, ReadsFirstLineAndExitStatus) {
  common::ChildProcess child(test_support::spiraldnc_binary(), {"--version"});
  EXPECT_EQ(child.read_line(10).rfind("spiraldnc ", 0), 0u);
  EXPECT_EQ(child.wait(10), 0);
}

TEST(ChildProcess, ReportsUsageErrorExitStatus) {
  common::ChildProcess child(test_support::spiraldnc_binary(), {"no-such-command"});
  EXPECT_EQ(child.wait(10), 2);
}

TEST(ChildProcess, ReadLineTimesOutOnSilentChild) {
  common::ChildProcess child("/bin/sleep", {"5"});
  EXPECT_THROW(child.read_line(0.2), common::RuntimeError);
  child.signal(SIGTERM);
  EXPECT_EQ(child.wait(5), 128 + SIGTERM);
}

TEST(ChildProcess, ReadLineFailsWhenChildExitsSilently) {
  common::ChildProcess child("/bin/true", {});
  EXPECT_THROW(child.read_line(5), common::RuntimeError);
}

// Its stderr goes to the file asked for, and what it used is known once it has exited.
TEST(ChildProcess, SendsStderrToAFileAndReportsItsUsage) {
  test_support::TempDir dir;
  const auto err = dir.path() / "stderr.txt";
  common::ChildProcess child(test_support::spiraldnc_binary(), {"no-such-command"}, err.string());
  EXPECT_EQ(child.wait(10), 2);
  EXPECT_NE(test_support::slurp(err.string()).find("unknown command 'no-such-command'"), std::string::npos);
  EXPECT_GT(child.usage().peak_rss_kb, 0);
  EXPECT_GE(child.usage().cpu_s, 0);
}

// A child whose output is no longer read is told so, not waited on.
TEST(ChildProcess, ReadingAfterCloseStdoutIsAnError) {
  common::ChildProcess child(test_support::spiraldnc_binary(), {"--version"});
  child.close_stdout();
  EXPECT_THROW(child.read_line(1), common::RuntimeError);
  child.wait(10);
}

TEST(ChildProcess, DestructorEndsRunningChild) {
  pid_t pid = -1;
  {
    common::ChildProcess child("/bin/sleep", {"30"});
    pid = child.pid();
  }
  EXPECT_NE(::kill(pid, 0), 0);  // reaped: no such process any more
}

}  // namespace
