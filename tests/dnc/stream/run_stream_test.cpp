#include "dnc/stream/stream_request.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>

#include <fstream>

#include "common/error.h"
#include "dnc/journal/journal_reader.h"
#include "dnc/support/pty_controller.h"
#include "dnc/support/stream_fixture.h"
#include "dnc/support/test_programs.h"
#include "support/temp_dir.h"

namespace dnc {
namespace {

using dnc_test::ControllerSettings;
using dnc_test::PtyController;

TEST(RunStream, SendsTheWholeProgramVerbatimWithFramingAndJournalsCompletion) {
  test_support::TempDir dir;
  const std::string text = dnc_test::finishing_program(120);
  const auto program = dir.write("PART.MPF", text);
  PtyController controller({.line_bytes_per_s = 11520});
  StreamRequest request = dnc_test::test_request(program, controller.port(), 115200);
  request.port.leader_bytes = 3;
  const StreamOutcome outcome = run_stream(request);
  ASSERT_EQ(outcome.status, StreamStatus::Completed) << outcome.reason;
  EXPECT_EQ(outcome.exit_code(), 0);
  ASSERT_TRUE(controller.wait_done(5));
  EXPECT_EQ(controller.received(), std::string(3, '\0') + text + "\x1A");
  const JournalState journal = read_journal(default_journal_path(program));
  EXPECT_TRUE(journal.completed());
  ASSERT_TRUE(journal.progress);
  EXPECT_EQ(journal.progress->written_bytes, text.size() + 4);
  EXPECT_GT(journal.progress->resume_point, 0u);  // ;RESUME comments were seen
}

TEST(RunStream, CrLfLineEndsFromTheProfile) {
  test_support::TempDir dir;
  const auto program = dir.write("P.MPF", "G90 G17 G71 G94\r\nG0 Z10\nM30\n");
  PtyController controller({.line_bytes_per_s = 11520});
  StreamRequest request = dnc_test::test_request(program, controller.port(), 115200);
  request.port.line_ending = common::LineEnding::CrLf;
  request.port.end_of_transmission_char.reset();
  ASSERT_EQ(run_stream(request).status, StreamStatus::Completed);
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_EQ(controller.received(), "G90 G17 G71 G94\r\nG0 Z10\r\nM30\r\n");
}

// At every baud the controller may see at most 32 bytes after it sent XOFF, counting every byte written, and
// nothing overflows: one stream each, judged as it comes. The streamer reads what is waiting before every
// write, so an XOFF that came during a stall of ours stops the next byte.
TEST(RunStream, XoffHoldsWithAtMost32BytesAfterIt) {
  for (const int baud : {1200, 9600, 38400, 115200}) {  // 1200: about 3 s
    const double rate = baud / 10.0;
    test_support::TempDir dir;
    const int moves = std::max(12, static_cast<int>(rate * 1.0 / 24));  // about 1 s of line time
    const std::string text = dnc_test::finishing_program(moves);
    const auto program = dir.write("PART.MPF", text);
    PtyController controller({.line_bytes_per_s = rate,
                              .buffer_bytes = 256,
                              .xoff_free_below = 120,
                              .xon_free_above = 200,
                              .execute_bytes_per_s = rate * 0.4});
    const StreamOutcome outcome = run_stream(dnc_test::test_request(program, controller.port(), baud));
    ASSERT_EQ(outcome.status, StreamStatus::Completed) << baud << ": " << outcome.reason;
    ASSERT_TRUE(controller.wait_done(10));
    EXPECT_GE(controller.xoff_sent(), 2u) << baud;
    EXPECT_EQ(controller.received(), text + "\x1A") << baud;
    EXPECT_GE(outcome.xoff_count, 2u);
    std::printf("%d baud: %zu XOFF, at most %zu bytes after one%s\n", baud, controller.xoff_sent(),
                controller.max_after_xoff(), controller.overflow() ? ", OVERFLOW" : "");
    EXPECT_FALSE(controller.overflow()) << baud;
    EXPECT_LE(controller.max_after_xoff(), 32u) << baud;
  }
}

TEST(RunStream, KeepsAtLeast97PercentOfTheLineRateWithoutXoff) {
  for (const int baud : {38400, 115200}) {
    const double rate = baud / 10.0;
    test_support::TempDir dir;
    const std::string text = dnc_test::finishing_program(static_cast<int>(rate * 1.5 / 22));
    const auto program = dir.write("PART.MPF", text);
    PtyController controller({.line_bytes_per_s = rate, .buffer_bytes = 1 << 30});
    const StreamOutcome outcome = run_stream(dnc_test::test_request(program, controller.port(), baud));
    ASSERT_EQ(outcome.status, StreamStatus::Completed) << outcome.reason;
    ASSERT_TRUE(controller.wait_done(5));
    EXPECT_EQ(controller.received(), text + "\x1A") << baud;
    const double measured = double(controller.received().size() - 1) / controller.receive_seconds();
    std::printf("%d baud: %.0f B/s at the controller, line efficiency %.4f\n", baud, measured, outcome.line_efficiency);
    EXPECT_GE(measured / rate, 0.97) << baud << " baud: " << measured << " B/s at the controller";
    EXPECT_GE(outcome.line_efficiency, 0.97) << baud;
  }
}

TEST(RunStream, StrictCheckStopsBeforeAnythingIsSent) {
  test_support::TempDir dir;
  std::string text = dnc_test::finishing_program(40);
  text.insert(text.find("M5\n"), "G1 X1 Q7\n");
  const auto program = dir.write("BAD.MPF", text);
  PtyController controller({});
  try {
    run_stream(dnc_test::test_request(program, controller.port(), 115200));
    FAIL() << "a bad block was accepted";
  } catch (const common::InputError& e) {
    const std::string line = std::to_string(std::count(text.begin(), text.begin() + text.find("G1 X1 Q7"), '\n') + 1);
    EXPECT_NE(std::string(e.what()).find("BAD.MPF:" + line + ":"), std::string::npos) << e.what();
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_TRUE(controller.received().empty());
}

TEST(RunStream, WarnCheckSendsTheBadBlockAnyway) {
  test_support::TempDir dir;
  const std::string text = "G90 G17 G71 G94\nG1 X1 Q7\nM30\n";
  const auto program = dir.write("BAD.MPF", text);
  PtyController controller({});
  StreamRequest request = dnc_test::test_request(program, controller.port(), 115200);
  request.check = CheckMode::Warn;
  ASSERT_EQ(run_stream(request).status, StreamStatus::Completed);
  ASSERT_TRUE(controller.wait_done(2));
  EXPECT_EQ(controller.received(), text + "\x1A");
}

TEST(RunStream, XoffHeldPastTheTimeoutAbortsWithTheJournalOnDisk) {
  test_support::TempDir dir;
  const auto program = dir.write("PART.MPF", dnc_test::finishing_program(50));
  PtyController controller({.hold_xoff_s = 30});
  StreamRequest request = dnc_test::test_request(program, controller.port(), 115200);
  request.port.xoff_warn_s = 0.2;
  request.port.xoff_abort_s = 0.4;
  request.port.xoff_timeout_action = common::XoffTimeoutAction::Abort;
  const StreamOutcome outcome = run_stream(request);
  EXPECT_EQ(outcome.status, StreamStatus::XoffTimeout) << outcome.reason;
  EXPECT_EQ(outcome.exit_code(), 1);
  EXPECT_NE(outcome.resume_hint.find("spiraldnc resume --journal"), std::string::npos);
  const JournalState journal = read_journal(outcome.journal);
  ASSERT_TRUE(journal.end);
  EXPECT_FALSE(journal.completed());
}

TEST(RunStream, LineDroppedEndsTheJobResumably) {
  test_support::TempDir dir;
  const auto program = dir.write("PART.MPF", dnc_test::finishing_program(200));
  PtyController controller({.drop_at_byte = 1500});
  const StreamOutcome outcome = run_stream(dnc_test::test_request(program, controller.port(), 115200));
  EXPECT_EQ(outcome.status, StreamStatus::LineLost) << outcome.reason;
  EXPECT_EQ(outcome.exit_code(), 1);
  EXPECT_FALSE(outcome.resume_hint.empty());
  const JournalState journal = read_journal(outcome.journal);
  EXPECT_FALSE(journal.completed());
  ASSERT_TRUE(journal.progress);
  EXPECT_GE(journal.progress->written_bytes, 1500u);
  EXPECT_LE(journal.progress->drained_bytes, journal.progress->written_bytes);
}

TEST(RunStream, StartWithXonWaitsForTheControl) {
  test_support::TempDir dir;
  const std::string text = "G90\nM30\n";
  const auto program = dir.write("P.MPF", text);
  {
    PtyController controller({.start_with_xon = true});
    StreamRequest request = dnc_test::test_request(program, controller.port(), 115200);
    request.port.start_with_xon = true;
    EXPECT_EQ(run_stream(request).status, StreamStatus::Completed);
  }
  {
    PtyController silent({});
    StreamRequest request = dnc_test::test_request(program, silent.port(), 115200);
    request.port.start_with_xon = true;
    request.port.start_timeout_s = 0.3;
    request.journal = dir.path() / "second.journal";
    const StreamOutcome outcome = run_stream(request);
    EXPECT_EQ(outcome.status, StreamStatus::StartTimeout) << outcome.reason;
    EXPECT_TRUE(silent.received().empty());
  }
}

TEST(RunStream, UnfinishedJournalIsNotOverwritten) {
  test_support::TempDir dir;
  const auto program = dir.write("PART.MPF", dnc_test::finishing_program(200));
  {
    PtyController controller({.drop_at_byte = 500});
    ASSERT_EQ(run_stream(dnc_test::test_request(program, controller.port(), 115200)).status, StreamStatus::LineLost);
  }
  PtyController controller({});
  EXPECT_THROW(run_stream(dnc_test::test_request(program, controller.port(), 115200)), common::InputError);
}

}  // namespace
}  // namespace dnc
