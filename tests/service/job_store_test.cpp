// The job database on a real SQLite file: jobs and their states survive reopening (as after a restart),
// the queue's order, progress, interruptions counted, and a database killed mid-write still checks whole.
#include "service/job_store.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <sqlite3.h>

#include "support/temp_dir.h"

namespace service {
namespace {

TEST(JobStore, JobsKeepTheirStatesAcrossAReopen) {
  test_support::TempDir dir;
  const auto file = dir.path() / "jobs.db";
  std::int64_t a = 0, b = 0, c = 0;
  {
    JobStore store(file);
    EXPECT_EQ(store.newest_id(), 0);
    a = store.add("mill-1", dir.path() / "a.mpf", dir.path() / "a.journal");
    b = store.add("mill-1", dir.path() / "b.mpf", dir.path() / "b.journal");
    c = store.add("mill-2", dir.path() / "c.mpf", dir.path() / "c.journal");
    store.set_state(a, JobState::Streaming);
    store.set_progress(a, {120, 4096, 3});
    store.set_state(c, JobState::Held, "held by XOFF");
  }
  JobStore store(file);
  const auto got = store.get(a);
  ASSERT_TRUE(got);
  EXPECT_EQ(got->state, JobState::Streaming);
  EXPECT_EQ(got->blocks_sent, 120u);
  EXPECT_EQ(got->bytes_sent, 4096u);
  EXPECT_EQ(got->xoff_holds, 3u);
  EXPECT_EQ(got->program, dir.path() / "a.mpf");
  EXPECT_EQ(store.newest_id(), c);
  EXPECT_EQ(store.next_queued("mill-1")->id, b);
  EXPECT_FALSE(store.next_queued("mill-2"));
  const auto running = store.left_running();
  ASSERT_EQ(running.size(), 2u);
  EXPECT_EQ(running[0].id, a);
  EXPECT_EQ(running[1].id, c);
  store.set_state(a, JobState::Interrupted, "the service stopped while it streamed", 340);
  EXPECT_EQ(store.get(a)->interruptions, 1u);
  EXPECT_EQ(*store.get(a)->restart_line, 340);
  store.set_state(a, JobState::Queued, "resumed");
  EXPECT_FALSE(store.get(a)->restart_line);
  EXPECT_EQ(store.list().size(), 3u);
  EXPECT_EQ(store.list().front().id, c);  // newest first
  EXPECT_EQ(store.list(std::string("mill-1")).size(), 2u);
  EXPECT_FALSE(store.get(999));
  EXPECT_EQ(store.integrity_check(), "ok");
}

// A database from before the dry-run columns: its jobs read back without a dry run, and new ones record theirs.
TEST(JobStore, AnOlderDatabaseGainsTheDryRunColumns) {
  test_support::TempDir dir;
  const auto file = dir.path() / "jobs.db";
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(file.c_str(), &db), SQLITE_OK);
  ASSERT_EQ(
      sqlite3_exec(db,
                   "CREATE TABLE jobs (id INTEGER PRIMARY KEY AUTOINCREMENT, machine TEXT NOT NULL, "
                   "state TEXT NOT NULL, program TEXT NOT NULL, journal TEXT NOT NULL, created_utc TEXT NOT NULL, "
                   "updated_utc TEXT NOT NULL, blocks_sent INTEGER NOT NULL DEFAULT 0, bytes_sent INTEGER NOT "
                   "NULL DEFAULT 0, xoff_holds INTEGER NOT NULL DEFAULT 0, interruptions INTEGER NOT NULL DEFAULT "
                   "0, restart_line INTEGER, reason TEXT NOT NULL DEFAULT '', line_fraction REAL);"
                   "INSERT INTO jobs (machine, state, program, journal, created_utc, updated_utc) VALUES "
                   "('mill-1', 'completed', 'a.mpf', 'a.journal', 'x', 'x');",
                   nullptr, nullptr, nullptr),
      SQLITE_OK);
  sqlite3_close(db);
  JobStore store(file);
  const auto old = store.get(1);
  ASSERT_TRUE(old);
  EXPECT_EQ(old->state, JobState::Completed);
  EXPECT_TRUE(old->dryrun.summary.empty());
  EXPECT_TRUE(old->dryrun.errormap.empty());
  const std::int64_t id = store.add("mill-1", dir.path() / "b.mpf", dir.path() / "b.journal");
  store.set_dryrun(id, {"dry run passed", dir.path() / "b.png"});
  EXPECT_EQ(store.get(id)->dryrun.summary, "dry run passed");
  EXPECT_EQ(store.get(id)->dryrun.errormap, dir.path() / "b.png");
  EXPECT_EQ(store.integrity_check(), "ok");
}

TEST(JobStore, StateNamesReadBack) {
  for (JobState s : {JobState::Queued, JobState::Streaming, JobState::Held, JobState::Completed, JobState::Interrupted,
                     JobState::Cancelled, JobState::Failed}) {
    EXPECT_EQ(job_state_from(to_string(s)), s);
  }
  EXPECT_FALSE(job_state_from("running"));
}

// A writer killed (SIGKILL) in the middle of its updates: every state change it committed is there, and the
// file is sound.
TEST(JobStore, AWriterKilledMidUpdateLeavesASoundDatabase) {
  test_support::TempDir dir;
  const auto file = dir.path() / "jobs.db";
  std::int64_t id = 0;
  {
    JobStore store(file);
    id = store.add("mill-1", dir.path() / "a.mpf", dir.path() / "a.journal");
  }
  int pipe_fd[2];
  ASSERT_EQ(::pipe(pipe_fd), 0);
  const pid_t child = ::fork();
  if (child == 0) {
    JobStore store(file);
    store.set_state(id, JobState::Streaming);
    const char ready = 'r';
    (void)::write(pipe_fd[1], &ready, 1);
    for (std::uint64_t i = 1;; ++i) store.set_progress(id, {i, i * 30, 0});
  }
  char ready = 0;
  ASSERT_EQ(::read(pipe_fd[0], &ready, 1), 1);
  ::usleep(200000);
  ::kill(child, SIGKILL);
  ::waitpid(child, nullptr, 0);
  JobStore store(file);
  EXPECT_EQ(store.integrity_check(), "ok");
  const auto job = store.get(id);
  ASSERT_TRUE(job);
  EXPECT_EQ(job->state, JobState::Streaming);
  EXPECT_GT(job->blocks_sent, 0u);
  EXPECT_EQ(job->bytes_sent, job->blocks_sent * 30);  // one transaction each: never half an update
}

}  // namespace
}  // namespace service
