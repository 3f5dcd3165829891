// `spiraldnc stream` / `resume` as a user runs them: signals, the port lock, exit codes and messages.
#include <gtest/gtest.h>

#include "dnc/journal/journal_reader.h"
#include "dnc/port/serial_line.h"
#include "dnc/support/pty_controller.h"
#include "dnc/support/test_programs.h"
#include "support/temp_dir.h"

namespace dnc {
namespace {

using test_support::run_command;

std::string stream_cmd(const std::filesystem::path& program, const std::string& port, const std::string& extra = "") {
  return test_support::spiraldnc_binary() + " stream " + program.string() + " --port " + port + " " + extra;
}

TEST(StreamCommand, SigintStopsAtABlockBoundaryWithTheJournalOnDisk) {
  test_support::TempDir dir;
  const auto program = dir.write("PART.MPF", dnc_test::finishing_program(400));
  // 9600 baud and a slow control: the job is still running when the signal arrives.
  dnc_test::PtyController controller(
      {.line_bytes_per_s = 960, .buffer_bytes = 1024, .xon_free_above = 600, .execute_bytes_per_s = 600});
  std::string line = "(";
  line.append(stream_cmd(program, controller.port(), "--baud 9600 --progress lines"));
  line.append(" & pid=$!; sleep 1; kill -INT $pid; wait $pid)");
  const auto r = run_command(line);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("interrupted"), std::string::npos) << r.err;
  std::string hint = "resume with: spiraldnc resume --journal ";
  hint.append(program.string()).append(".journal");
  EXPECT_NE(r.err.find(hint), std::string::npos) << r.err;
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  const std::string got = controller.received();
  ASSERT_FALSE(got.empty());
  EXPECT_EQ(got.back(), '\n') << "stopped inside a block";
  EXPECT_LT(got.size(), dnc_test::finishing_program(400).size());
  const JournalState journal = read_journal(program.string() + ".journal");
  ASSERT_TRUE(journal.end);
  EXPECT_FALSE(journal.completed());
  EXPECT_NE(journal.end->reason.find("interrupted"), std::string::npos);
  EXPECT_EQ(journal.end->written_bytes, got.size());
}

TEST(StreamCommand, ASecondStreamOnTheSamePortIsRefused) {
  test_support::TempDir dir;
  const auto program = dir.write("PART.MPF", dnc_test::finishing_program(10));
  dnc_test::PtyController controller({});
  common::PortProfile port = common::default_port_profile();
  const SerialLine first(controller.port(), port);
  const auto r = run_command(stream_cmd(program, controller.port()));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("in use by another job"), std::string::npos) << r.err;
  EXPECT_TRUE(controller.received().empty());
}

TEST(StreamCommand, NotATtyAndBadOptionsExitWith2) {
  test_support::TempDir dir;
  const auto program = dir.write("PART.MPF", dnc_test::finishing_program(10));
  auto r = run_command(stream_cmd(program, program.string()));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("not a tty"), std::string::npos) << r.err;
  r = run_command(stream_cmd(program, "/dev/null", "--check sometimes"));
  EXPECT_EQ(r.exit_code, 2);
  r = run_command(stream_cmd(program, "/dev/null", "--baud 12345"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("12345"), std::string::npos) << r.err;
}

TEST(StreamCommand, ResumeOfAMissingJournalExitsWith2) {
  const auto r = run_command(test_support::spiraldnc_binary() + " resume --journal /nonexistent/job.journal");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no such journal"), std::string::npos) << r.err;
}

TEST(StreamCommand, PlainProgressLinesAndASummaryWhenNotATerminal) {
  test_support::TempDir dir;
  const auto program = dir.write("PART.MPF", dnc_test::finishing_program(200));
  dnc_test::PtyController controller({});
  const auto r = run_command(stream_cmd(program, controller.port(), "--baud 115200"));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("progress: "), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find('\r'), std::string::npos);  // no bar redraws into a log
  EXPECT_NE(r.err.find("completed: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("of the 11520 B/s line"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace dnc
