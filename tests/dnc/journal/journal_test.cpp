#include <gtest/gtest.h>

#include <fstream>
#include <limits>

#include "common/error.h"
#include "dnc/journal/journal_reader.h"
#include "dnc/journal/journal_writer.h"
#include "dnc/journal/program_hash.h"
#include "dnc/resume/resume_job.h"
#include "support/temp_dir.h"
#include "dnc/support/test_programs.h"

namespace dnc {
namespace {

using test_support::TempDir;

struct JournalFixture : ::testing::Test {
  TempDir dir;
  std::filesystem::path program = dir.write("PART.MPF", dnc_test::finishing_program(100));
  std::filesystem::path journal = dir.path() / "PART.MPF.journal";

  void write_job(int progress_records, bool completed) {
    const FileDigest digest = sha256_file(program);
    JobRecord job;
    job.program = program.string();
    job.size_bytes = digest.size_bytes;
    job.sha256_hex = digest.sha256_hex;
    job.device = "/dev/null";
    job.baud = 115200;
    job.parity = "none";
    job.handshake = "xonxoff";
    job.line_ending = "LF";
    job.buffer_size_bytes = 4096;
    job.created_utc = utc_now_iso();
    auto writer = JournalWriter::create(journal, job, SegmentRecord{});
    JournalWriter& w = *writer;
    for (int i = 1; i <= progress_records; ++i) {
      ProgressRecord p;
      p.written_bytes = 100u * i;
      p.written_block = 5u * i;
      p.drained_bytes = 100u * i - 20;
      p.drained_block = 5u * i - 1;
      w.append(encode(p), true);
    }
    if (completed) {
      EndRecord e;
      e.completed = true;
      e.reason = "completed";
      w.append(encode(e), true);
    }
  }
  std::string text() const {
    std::ifstream in(journal, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  }
  void replace_text(const std::string& t) const { std::ofstream(journal, std::ios::binary | std::ios::trunc) << t; }
  ResumeRequest resume_request() const {
    ResumeRequest r;
    r.journal = journal;
    return r;
  }
};

TEST_F(JournalFixture, RoundTripKeepsTheLastProgress) {
  write_job(3, false);
  const JournalState s = read_journal(journal);
  EXPECT_EQ(s.job.program, program.string());
  EXPECT_EQ(s.job.sha256_hex.size(), 64u);
  ASSERT_TRUE(s.progress);
  EXPECT_EQ(s.progress->written_bytes, 300u);
  EXPECT_EQ(s.progress->drained_block, 14u);
  EXPECT_FALSE(s.completed());
  EXPECT_EQ(s.torn_tail_bytes, 0u);
}

TEST_F(JournalFixture, TornLastRecordIsIgnored) {
  write_job(3, false);
  std::string t = text();
  t.resize(t.size() - 17);  // power lost in the middle of the third progress record
  replace_text(t);
  const JournalState s = read_journal(journal);
  ASSERT_TRUE(s.progress);
  EXPECT_EQ(s.progress->written_bytes, 200u);
  EXPECT_GT(s.torn_tail_bytes, 0u);
}

// A resume appends its segment after the torn record is cut off, so the journal reads back whole and the
// resumed job can be resumed again.
TEST_F(JournalFixture, AResumeAppendsAfterCuttingATornRecordOff) {
  write_job(3, false);
  std::string t = text();
  t.resize(t.size() - 17);
  replace_text(t);
  const JournalState torn = read_journal(journal);
  ASSERT_GT(torn.torn_tail_bytes, 0u);
  {
    auto writer = JournalWriter::append_to(journal, torn.torn_tail_bytes);
    SegmentRecord segment;
    segment.index = torn.segments;
    writer->append(encode(segment), true);
    ProgressRecord p;
    p.segment = segment.index;
    p.written_bytes = 50;
    writer->append(encode(p), true);
  }
  const JournalState s = read_journal(journal);
  EXPECT_EQ(s.torn_tail_bytes, 0u);
  EXPECT_EQ(s.segments, torn.segments + 1);
  ASSERT_TRUE(s.progress);
  EXPECT_EQ(s.progress->written_bytes, 50u);
}

TEST_F(JournalFixture, NulTailIsATornRecord) {
  write_job(2, false);
  replace_text(text() + std::string(4096, '\0'));
  EXPECT_EQ(read_journal(journal).progress->written_bytes, 200u);
}

TEST_F(JournalFixture, CorruptionBeforeTheEndIsAnError) {
  write_job(3, false);
  std::string t = text();
  const auto at = t.find("\"written_bytes\":200");
  ASSERT_NE(at, std::string::npos);
  t[at + 17] = '9';  // bit rot in a complete, non-final record: the CRC catches it
  replace_text(t);
  try {
    read_journal(journal);
    FAIL() << "corruption accepted";
  } catch (const common::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(":4: corrupt journal (CRC mismatch)"), std::string::npos) << e.what();
  }
}

TEST_F(JournalFixture, MissingFileIsAClearError) {
  try {
    read_journal(dir.path() / "nope.journal");
    FAIL();
  } catch (const common::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("nope.journal: no such journal"), std::string::npos);
  }
}

TEST_F(JournalFixture, CompletedJobIsNotResumed) {
  write_job(2, true);
  EXPECT_TRUE(read_journal(journal).completed());
  try {
    plan_resume(resume_request());
    FAIL();
  } catch (const common::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("the job completed"), std::string::npos) << e.what();
  }
}

TEST_F(JournalFixture, ChangedProgramIsNotResumed) {
  write_job(2, false);
  std::ofstream(program, std::ios::app) << "; edited\n";
  try {
    plan_resume(resume_request());
    FAIL();
  } catch (const common::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("the program changed"), std::string::npos) << e.what();
  }
}

TEST_F(JournalFixture, UnfinishedJobBlocksANewStreamOnTheSameJournal) {
  write_job(1, false);
  EXPECT_THROW(require_free_for_new_job(journal), common::InputError);
  write_job(1, true);
  EXPECT_NO_THROW(require_free_for_new_job(journal));
}

// Write-ahead: disk is reserved ahead of the records (16 KiB at least, topped up as they come), and the
// reservation neither changes the file's size nor leaves anything a reader would take for a record.
TEST_F(JournalFixture, DiskIsReservedAheadOfTheRecordsAndToppedUp) {
  write_job(0, false);
  auto writer = JournalWriter::append_to(journal);
  if (writer->room_bytes() == std::numeric_limits<std::uint64_t>::max())
    GTEST_SKIP() << "this file system cannot reserve space (no fallocate)";
  EXPECT_GE(writer->room_bytes(), 16u * 1024);
  const std::uintmax_t size_before = std::filesystem::file_size(journal);
  std::uintmax_t appended = 0;
  for (int i = 1; i <= 600; ++i) {  // about 60 KiB: past the first reservation
    ProgressRecord p;
    p.written_bytes = 100u * i;
    p.written_block = 5u * i;
    const std::string record = encode(p);
    appended += record.size();
    writer->append(record, i % 50 == 0);
    if (i % 100 == 0) {
      writer->sync();
      EXPECT_GE(writer->room_bytes(), 16u * 1024) << "after " << i << " records";
    }
  }
  writer->sync();
  EXPECT_EQ(std::filesystem::file_size(journal), size_before + appended);
  writer.reset();
  const JournalState state = read_journal(journal);
  EXPECT_EQ(state.torn_tail_bytes, 0u);
  ASSERT_TRUE(state.progress);
  EXPECT_EQ(state.progress->written_block, 3000u);
}

TEST(ProgramHash, KnownSha256AndCrc) {
  TempDir dir;
  const auto p = dir.write("abc", "abc");
  EXPECT_EQ(sha256_file(p).sha256_hex, "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(crc32("123456789"), 0xCBF43926u);
}

}  // namespace
}  // namespace dnc
