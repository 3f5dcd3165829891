#include "app/dryrun/child_process.h"

#include <gtest/gtest.h>
#include <signal.h>

#include "common/error.h"
#include "support/temp_dir.h"

namespace {

TEST(ChildProcess, ReadsFirstLineAndExitStatus) {
  app::ChildProcess child(test_support::spiraldnc_binary(), {"--version"});
  EXPECT_EQ(child.read_line(10).rfind("spiraldnc ", 0), 0u);
  EXPECT_EQ(child.wait(10), 0);
}

TEST(ChildProcess, ReportsUsageErrorExitStatus) {
  app::ChildProcess child(test_support::spiraldnc_binary(), {"no-such-command"});
  EXPECT_EQ(child.wait(10), 2);
}

TEST(ChildProcess, ReadLineTimesOutOnSilentChild) {
  app::ChildProcess child("/bin/sleep", {"5"});
  EXPECT_THROW(child.read_line(0.2), common::RuntimeError);
  child.signal(SIGTERM);
  EXPECT_EQ(child.wait(5), 128 + SIGTERM);
}

TEST(ChildProcess, ReadLineFailsWhenChildExitsSilently) {
  app::ChildProcess child("/bin/true", {});
  EXPECT_THROW(child.read_line(5), common::RuntimeError);
}

TEST(ChildProcess, DestructorEndsRunningChild) {
  pid_t pid = -1;
  {
    app::ChildProcess child("/bin/sleep", {"30"});
    pid = child.pid();
  }
  EXPECT_NE(::kill(pid, 0), 0);  // reaped: no such process any more
}

}  // namespace
