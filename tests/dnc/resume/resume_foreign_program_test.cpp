// Resume of a program spiraldnc did not write: one approach, then one continuous feed path, no ;RESUME marks
// (as another CAM system writes a finishing pass). The line is dropped from 37 % to 95 % of the way; the
// resume must restart within a reload buffer of where the control stopped (not at the program's approach),
// enter from the safe height with the modal state restored, and run the rest exactly as an uninterrupted run.
#include <gtest/gtest.h>

#include "dnc/journal/journal_reader.h"
#include "dnc/support/resume_harness.h"
#include "dnc/support/test_programs.h"

namespace dnc {
namespace {

TEST(ResumeForeignProgram, RestartsWithinABufferOfTheStopNotAtTheApproach) {
  test_support::TempDir dir;
  const std::string text = dnc_test::finishing_program(1800, 0);  // no marks: ~40 KB, 1,800 feed blocks
  const std::string program = dir.write("OTHER.MPF", text).string();
  const std::size_t buffer_bytes = 4096;
  const std::string profile = machine_profile_with_buffer(dir, buffer_bytes);
  const std::vector<Row> reference = uninterrupted_run(dir, program, profile);
  ASSERT_GT(reference.size(), 1800u);
  const double bytes_per_line = double(text.size()) / 1810;
  for (const double fraction : {0.37, 0.6, 0.95}) {
    SCOPED_TRACE(testing::Message() << "dropped at " << fraction * 100 << " %");
    const auto drop_at = static_cast<std::size_t>(fraction * double(text.size()));
    const std::string tag = std::to_string(int(fraction * 100));
    const std::string journal = (dir.path() / ("job" + tag + ".journal")).string();
    const std::size_t last_executed =
        stream_and_drop(program, journal, drop_at, (dir.path() / ("t1-" + tag + ".csv")).string(), profile);
    const std::string trace2 = (dir.path() / ("t2-" + tag + ".csv")).string();
    ASSERT_TRUE(resume_on_a_fresh_control(journal, trace2, profile));
    const JournalState state = read_journal(journal);
    EXPECT_TRUE(state.completed());
    const std::size_t restart = state.segment.restart_block;
    EXPECT_LE(restart, last_executed + 1);  // no block lost
    // Close: at most a reload buffer (and its margin, and the block in execution) before the stop.
    const auto buffer_lines = static_cast<std::size_t>((buffer_bytes + 64) / bytes_per_line) + 2;
    EXPECT_GE(restart + buffer_lines, last_executed) << "restart " << restart << ", stopped after " << last_executed;
    expect_resumed_run_matches(reference, read_trace(trace2), restart, 10.0, 300.0);
  }
}

}  // namespace
}  // namespace dnc
