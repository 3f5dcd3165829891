// ProgressJournal: a send's progress and end records, read back as resume reads them.
#include "dnc/stream/progress_journal.h"

#include <gtest/gtest.h>

#include "dnc/journal/journal_reader.h"
#include "support/temp_dir.h"

namespace {

dnc::JobRecord a_job() {
  dnc::JobRecord job;
  job.program = "/tmp/PART.MPF";
  job.device = "/dev/null";
  job.baud = 115200;
  job.parity = "none";
  job.handshake = "xonxoff";
  job.line_ending = "LF";
  job.buffer_size_bytes = 4096;
  job.created_utc = dnc::utc_now_iso();
  return job;
}

TEST(ProgressJournal, RecordsWhatTheLedgerKnowsAndClosesWithTheEndRecord) {
  test_support::TempDir dir;
  const auto path = dir.path() / "job.journal";
  {
    auto writer = dnc::JournalWriter::create(path, a_job(), dnc::SegmentRecord{});
    dnc::ProgressJournal journal(*writer, 0);
    dnc::SendLedger ledger(4096);
    ledger.on_written(40);
    ledger.on_block_written(12, true);
    ledger.set_queued(0);
    journal.record(ledger, 0.5, true);
    ledger.on_written(30);
    ledger.on_block_written(13, false);
    journal.close(ledger, 0.9, false, "line lost (Input/output error)");
  }
  const dnc::JournalState state = dnc::read_journal(path);
  ASSERT_TRUE(state.progress.has_value());
  EXPECT_EQ(state.progress->written_bytes, 70u);
  EXPECT_EQ(state.progress->written_block, 13u);
  EXPECT_EQ(state.progress->drained_bytes, 40u);
  EXPECT_EQ(state.progress->drained_block, 12u);
  EXPECT_EQ(state.progress->resume_point, 12u);
  EXPECT_DOUBLE_EQ(state.progress->elapsed_s, 0.9);
  ASSERT_TRUE(state.end.has_value());
  EXPECT_FALSE(state.completed());
  EXPECT_EQ(state.end->reason, "line lost (Input/output error)");
  EXPECT_EQ(state.end->written_block, 13u);
}

// Besides the clock, a record is due once kRecordEveryBytes have been written since the last one: a streamer
// killed outright then loses at most that much progress, whatever the line rate.
TEST(ProgressJournal, IsDueByBytesOnceAKibHasBeenWrittenSinceTheLastRecord) {
  test_support::TempDir dir;
  auto writer = dnc::JournalWriter::create(dir.path() / "job.journal", a_job(), dnc::SegmentRecord{});
  dnc::ProgressJournal journal(*writer, 0);
  dnc::SendLedger ledger(4096);
  ledger.on_written(dnc::kRecordEveryBytes - 1);
  EXPECT_FALSE(journal.due_by_bytes(ledger));
  ledger.on_written(1);
  EXPECT_TRUE(journal.due_by_bytes(ledger));
  journal.record(ledger, 0.1, true);
  EXPECT_FALSE(journal.due_by_bytes(ledger));
  ledger.on_written(dnc::kRecordEveryBytes);
  EXPECT_TRUE(journal.due_by_bytes(ledger));
}

// A progress record is due once a second has passed since the last durable one, and only when something
// moved since the last record of any kind.
TEST(ProgressJournal, IsDueOnlyWhenASecondHasPassedAndSomethingMoved) {
  test_support::TempDir dir;
  auto writer = dnc::JournalWriter::create(dir.path() / "job.journal", a_job(), dnc::SegmentRecord{});
  dnc::ProgressJournal journal(*writer, 0);
  dnc::SendLedger ledger(4096);
  ledger.on_written(10);
  const auto now = dnc::ProgressJournal::Clock::now();
  EXPECT_TRUE(journal.due(ledger, now));  // never recorded yet
  journal.record(ledger, 0.1, true);
  EXPECT_FALSE(journal.due(ledger, now + std::chrono::seconds(2)));  // nothing moved
  ledger.on_written(10);
  EXPECT_FALSE(journal.due(ledger, dnc::ProgressJournal::Clock::now()));  // moved, but within the second
  EXPECT_TRUE(journal.due(ledger, dnc::ProgressJournal::Clock::now() + std::chrono::seconds(2)));
}

}  // namespace
