// Resume through real ptys against the controller simulator (a separate process): the line is dropped at
// 20 seeded positions; after each, `spiraldnc resume` must make the control execute exactly the original
// program from the restart line, after a preamble whose first move is the retract, and the restart line
// must not lie past the first block the control had not executed.
#include <gtest/gtest.h>

#include <algorithm>
#include <csignal>
#include <optional>
#include <random>
#include <sstream>

#include "common/child_process.h"
#include "common/error.h"
#include "dnc/journal/journal_reader.h"
#include "dnc/support/resume_harness.h"
#include "dnc/support/test_programs.h"
#include "support/profile_files.h"
#include "support/pty_sim.h"
#include "support/temp_dir.h"

namespace dnc {
namespace {

using test_support::run_command;
using test_support::SimProcess;

TEST(ResumeAgainstSim, LineDroppedAt20SeededPositionsAndResumedEachTime) {
  test_support::TempDir dir;
  const std::string text = dnc_test::finishing_program(520, 20);  // ~12 KB: 3x this control's 4 KB buffer
  const std::string program = dir.write("PART.MPF", text).string();
  const std::string profile = machine_profile_with_buffer(dir, 4096);
  const std::vector<Row> reference = uninterrupted_run(dir, program, profile);
  ASSERT_GT(reference.size(), 510u);
  int mid_program = 0;  // restarts at a resume point inside the program (not the whole program again)

  std::mt19937 rng(20261214);
  std::uniform_int_distribution<std::size_t> position(200, text.size() - 50);
  for (int seed = 0; seed < 20; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const std::size_t drop_at = position(rng);
    const std::string journal = (dir.path() / ("job" + std::to_string(seed) + ".journal")).string();
    const std::string trace1 = (dir.path() / ("t1-" + std::to_string(seed) + ".csv")).string();
    const std::string trace2 = (dir.path() / ("t2-" + std::to_string(seed) + ".csv")).string();
    const std::size_t last_executed = stream_and_drop(program, journal, drop_at, trace1, profile);
    {
      SimProcess sim(sim_args(trace2, "", profile));
      const auto r = run_command(bin() + " resume --journal " + journal + " --port " + sim.port() +
                                 " --progress none --profile " + profile);
      ASSERT_EQ(r.exit_code, 0) << "drop at byte " << drop_at << ": " << r.err;
      ASSERT_EQ(sim.wait(20), 0) << sim.stderr_text();
    }
    const JournalState state = read_journal(journal);
    EXPECT_TRUE(state.completed());
    EXPECT_EQ(state.segments, 2);
    const std::size_t restart = state.segment.restart_block;
    // No block lost: the restart line is at or before the first line the control had not executed.
    EXPECT_LE(restart, last_executed + 1) << "drop at byte " << drop_at;
    expect_resumed_run_matches(reference, read_trace(trace2), restart, 10.0, 300.0);
    if (restart > 10) ++mid_program;
  }
  EXPECT_GE(mid_program, 10);
}

// The bundled profile assumes the family's largest reload buffer (30 KB): a line dropped 40 KB into a program
// restarts at least that far back, so no block the control held but never ran is skipped.
TEST(ResumeAgainstSim, WithTheDefaultBufferNoBlockIsSkipped) {
  test_support::TempDir dir;
  const std::string text = dnc_test::finishing_program(2200, 20);
  ASSERT_GT(text.size(), 45000u);
  const std::string program = dir.write("PART.MPF", text).string();
  const std::string journal = (dir.path() / "job.journal").string();
  const std::string trace1 = (dir.path() / "t1.csv").string(), trace2 = (dir.path() / "t2.csv").string();
  const std::size_t last_executed = stream_and_drop(program, journal, 40000, trace1);
  {
    SimProcess sim(sim_args(trace2));
    const auto r = run_command(bin() + " resume --journal " + journal + " --port " + sim.port() + " --progress none");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    ASSERT_EQ(sim.wait(30), 0) << sim.stderr_text();
  }
  const JournalState state = read_journal(journal);
  EXPECT_TRUE(state.completed());
  const std::size_t restart = state.segment.restart_block;
  EXPECT_LE(restart, last_executed + 1);
  EXPECT_GT(restart, 10u);  // still inside the program, not from its start
  // The resumed job ran every line from the restart on, as an uninterrupted run does.
  const std::string reference_trace = (dir.path() / "reference.csv").string();
  {
    SimProcess sim(sim_args(reference_trace));
    const auto r = run_command(bin() + " stream " + program + " --journal " + (dir.path() / "ref.journal").string() +
                               " --port " + sim.port() + " --baud 115200 --progress none");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    ASSERT_EQ(sim.wait(30), 0) << sim.stderr_text();
  }
  expect_resumed_run_matches(read_trace(reference_trace), read_trace(trace2), restart, 10.0, 300.0);
}

// A transfer with a subprogram sent before the main program, which calls it once per row (each call starts
// at the safe height, so each is a resume point): `rows` rows of about 30 bytes, the subprogram 12 moves.
std::string program_with_subprogram(int rows) {
  std::ostringstream p;
  p << "%_N_ROW_SPF\n;$PATH=/_N_SPF_DIR\nN5 G0 Z1\nN10 G1 Z-1 F300\nN15 G91\n";
  for (int i = 0; i < 5; ++i)
    p << "N" << 20 + 20 * i << " X4 F1500\nN" << 30 + 20 * i << " Y" << (i % 2 ? "" : "-") << "0.5\n";
  p << "N190 G90\nN200 G0 Z10\nN210 M17\n";
  p << "%_N_PART_MPF\n;$PATH=/_N_MPF_DIR\nN10 G90 G17 G71 G94 G64 T1 D1 S8000 M3\nN20 G0 X0 Y0 Z10\n";
  long n = 30;
  for (int r = 0; r < rows; ++r) {
    p << "N" << n << " G0 X" << (r / 100) * 25 << " Y" << (r % 100) * 2 << "\n";
    p << "N" << n + 1 << " ROW" << (r % 3 == 0 ? " P2" : "") << "\n";
    n += 2;
  }
  p << "N" << n << " M30\n";
  return p.str();
}

// Dropped while the main program runs its calls: the resume sends the subprogram again before the main
// program's header, restarts at a call at or before the first line not run, and the control then runs
// exactly what an uninterrupted run ran from there.
TEST(ResumeAgainstSim, AProgramCallingASubprogramResumesAtACallAndRunsItAgain) {
  test_support::TempDir dir;
  const std::string text = program_with_subprogram(400);  // ~9 KB of main program against a 4 KB buffer
  const std::string program = dir.write("PART.MPF", text).string();
  const std::string profile = machine_profile_with_buffer(dir, 4096);
  const std::string reference_trace = (dir.path() / "reference.csv").string();
  {
    SimProcess sim(sim_args(reference_trace, "", profile));
    const auto r =
        run_command(bin() + " stream " + program + " --journal " + (dir.path() / "ref.journal").string() + " --port " +
                    sim.port() + " --baud 115200 --progress none --check strict --profile " + profile);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    ASSERT_EQ(sim.wait(20), 0) << sim.stderr_text();
  }
  const std::vector<Row> reference = read_trace(reference_trace);
  ASSERT_GT(reference.size(), 400u * 11);
  for (const std::size_t drop_at : {text.size() / 2, text.size() - 900}) {
    SCOPED_TRACE("drop at byte " + std::to_string(drop_at));
    const std::string journal = (dir.path() / ("job" + std::to_string(drop_at) + ".journal")).string();
    const std::string trace1 = (dir.path() / ("t1-" + std::to_string(drop_at) + ".csv")).string();
    const std::string trace2 = (dir.path() / ("t2-" + std::to_string(drop_at) + ".csv")).string();
    const std::size_t last_executed = stream_and_drop(program, journal, drop_at, trace1, profile);
    ASSERT_TRUE(resume_on_a_fresh_control(journal, trace2, profile));
    const JournalState state = read_journal(journal);
    EXPECT_TRUE(state.completed());
    const std::size_t restart = state.segment.restart_block;
    // The trace numbers a called block by its call's line: a call cut short is run again whole.
    EXPECT_LE(restart, last_executed + 1);
    EXPECT_GT(restart, 30u);  // inside the main program, not from its start
    expect_resumed_run_matches(reference, read_trace(trace2), restart, 10.0, 300.0);
  }
}

// The journal's last progress record, or none yet (the journal missing or still empty).
std::optional<ProgressRecord> last_progress(const std::string& journal) {
  try {
    return read_journal(journal).progress;
  } catch (const common::InputError&) {
    return std::nullopt;
  }
}

// The streamer killed outright (SIGKILL: no handler runs, no end record, the journal's writer thread gone
// mid-record perhaps) once it has journalled `after_bytes` bytes; the control then runs its buffer dry and
// stops as a control does when its data stops. `resume` on a fresh control must restart at or before the
// first line that control had not run, enter from the safe height, and run the rest exactly as an
// uninterrupted run does.
TEST(ResumeAgainstSim, AStreamerKilledBySigkillIsResumedWithNoBlockLost) {
  test_support::TempDir dir;
  const std::string text = dnc_test::finishing_program(520, 20);
  const std::string program = dir.write("PART.MPF", text).string();
  const std::string profile = machine_profile_with_buffer(dir, 4096);
  const std::vector<Row> reference = uninterrupted_run(dir, program, profile);
  for (const std::uintmax_t after_bytes : {std::uintmax_t{2000}, text.size() / 2, text.size() - 2500}) {
    SCOPED_TRACE("killed after " + std::to_string(after_bytes) + " bytes");
    const std::string journal = (dir.path() / ("job" + std::to_string(after_bytes) + ".journal")).string();
    const std::string trace1 = (dir.path() / ("t1-" + std::to_string(after_bytes) + ".csv")).string();
    const std::string trace2 = (dir.path() / ("t2-" + std::to_string(after_bytes) + ".csv")).string();
    std::size_t last_executed = 0;
    {
      SimProcess sim(sim_args(trace1, "", profile));
      common::ChildProcess streamer(bin(),
                                    {"stream", program, "--journal", journal, "--port", sim.port(), "--baud", "115200",
                                     "--progress", "none", "--profile", profile},
                                    (dir.path() / "stream.err").string());
      const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
      for (;;) {
        const auto progress = last_progress(journal);
        if (progress && progress->written_bytes >= after_bytes) break;
        ASSERT_LT(std::chrono::steady_clock::now(), deadline) << "the streamer never got that far";
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
      }
      streamer.signal(SIGKILL);
      ASSERT_EQ(streamer.wait(10), 128 + SIGKILL);
      std::this_thread::sleep_for(std::chrono::milliseconds(300));  // the control runs its buffer dry
      sim.send_signal(SIGTERM);
      sim.wait(10);
    }
    for (const Row& row : read_trace(trace1)) last_executed = std::max(last_executed, row.block);
    ASSERT_FALSE(read_journal(journal).completed());
    ASSERT_TRUE(resume_on_a_fresh_control(journal, trace2, profile));
    const JournalState state = read_journal(journal);
    EXPECT_TRUE(state.completed());
    const std::size_t restart = state.segment.restart_block;
    EXPECT_LE(restart, last_executed + 1);
    if (after_bytes > 2000) {
      EXPECT_GT(restart, 10u);  // inside the program, not from its start
    }
    expect_resumed_run_matches(reference, read_trace(trace2), restart, 10.0, 300.0);
  }
}

// Write-ahead on a full disk: the streamer may write its journal 5 KiB long at most (a file size limit, as a
// full disk would stop it). It reserves what it may, sends no block it could not journal, stops at a block
// boundary with exit 1 saying why, and the job resumes (without the limit) with no block lost.
TEST(ResumeAgainstSim, AJournalOutOfDiskStopsAtABlockBoundaryAndResumesWithNoBlockLost) {
  test_support::TempDir dir;
  const std::string text = dnc_test::finishing_program(520, 20);
  const std::string program = dir.write("PART.MPF", text).string();
  const std::string profile = machine_profile_with_buffer(dir, 4096);
  const std::vector<Row> reference = uninterrupted_run(dir, program, profile);
  const std::string journal = (dir.path() / "job.journal").string();
  const std::string trace1 = (dir.path() / "t1.csv").string(), trace2 = (dir.path() / "t2.csv").string();
  {
    SimProcess sim(sim_args(trace1, "", profile));
    const auto r = run_command("prlimit --fsize=5120 " + bin() + " stream " + program + " --journal " + journal +
                               " --port " + sim.port() + " --baud 115200 --progress none --profile " + profile);
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_NE(r.err.find("no disk left to journal the next block"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("resume with: spiraldnc resume --journal"), std::string::npos) << r.err;
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    sim.send_signal(SIGTERM);
    sim.wait(10);
  }
  EXPECT_LE(std::filesystem::file_size(journal), 5120u);
  const JournalState stopped = read_journal(journal);
  ASSERT_TRUE(stopped.end);
  EXPECT_FALSE(stopped.completed());
  ASSERT_TRUE(stopped.progress);
  EXPECT_GT(stopped.progress->written_block, 20u);          // it did send while there was room
  EXPECT_LT(stopped.progress->written_bytes, text.size());  // and stopped before the end
  std::size_t last_executed = 0;
  for (const Row& row : read_trace(trace1)) last_executed = std::max(last_executed, row.block);
  ASSERT_TRUE(resume_on_a_fresh_control(journal, trace2, profile));
  const JournalState state = read_journal(journal);
  EXPECT_TRUE(state.completed());
  EXPECT_LE(state.segment.restart_block, last_executed + 1);
  expect_resumed_run_matches(reference, read_trace(trace2), state.segment.restart_block, 10.0, 300.0);
}

// The control resets after the last byte went out, while it still runs its buffer: the send completed, so
// resume refuses (nothing says the control did not finish) and tells the operator of --unfinished; with it
// the job restarts within the buffer and the control runs the rest as an uninterrupted run does.
TEST(ResumeAgainstSim, AResetAfterTheLastByteIsResumedWithUnfinished) {
  test_support::TempDir dir;
  const std::string text = dnc_test::finishing_program(520, 20);
  const std::string program = dir.write("PART.MPF", text).string();
  const std::string profile = machine_profile_with_buffer(dir, 4096);
  const std::vector<Row> reference = uninterrupted_run(dir, program, profile);
  const std::size_t lines = static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
  const std::string journal = (dir.path() / "job.journal").string();
  const std::string trace1 = (dir.path() / "t1.csv").string(), trace2 = (dir.path() / "t2.csv").string();
  {
    // Slow enough that the control holds its buffer well after the last byte: the reset comes then.
    SimProcess sim({"--once", "--baud", "115200", "--speed", "5", "--trace", trace1, "--profile", profile, "--fault",
                    "reset-at-block=" + std::to_string(lines - 60)});
    const auto r = run_command(bin() + " stream " + program + " --journal " + journal + " --port " + sim.port() +
                               " --baud 115200 --progress none --profile " + profile);
    EXPECT_EQ(r.exit_code, 0) << r.err;  // every byte was sent before the reset
    sim.wait(10);
  }
  ASSERT_TRUE(read_journal(journal).completed());
  std::size_t last_executed = 0;
  for (const Row& row : read_trace(trace1)) last_executed = std::max(last_executed, row.block);
  ASSERT_LT(last_executed, lines - 60);
  const auto refused = run_command(bin() + " resume --journal " + journal + " --port /dev/null --profile " + profile);
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find("resume with --unfinished"), std::string::npos) << refused.err;
  {
    SimProcess sim(sim_args(trace2, "", profile));
    const auto r = run_command(bin() + " resume --unfinished --journal " + journal + " --port " + sim.port() +
                               " --progress none --profile " + profile);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    ASSERT_EQ(sim.wait(20), 0) << sim.stderr_text();
  }
  const JournalState state = read_journal(journal);
  EXPECT_TRUE(state.completed());
  EXPECT_EQ(state.segments, 2);
  EXPECT_LE(state.segment.restart_block, last_executed + 1);
  expect_resumed_run_matches(reference, read_trace(trace2), state.segment.restart_block, 10.0, 300.0);
}

TEST(ResumeAgainstSim, AResumedJobCanBeResumedAgain) {
  test_support::TempDir dir;
  const std::string text = dnc_test::finishing_program(260, 20);
  const std::string program = dir.write("PART.MPF", text).string();
  const std::string journal = (dir.path() / "job.journal").string();
  stream_and_drop(program, journal, text.size() / 3, (dir.path() / "t1.csv").string());
  {
    SimProcess sim(sim_args((dir.path() / "t2.csv").string(), "drop-at-byte=1500"));
    const auto r = run_command(bin() + " resume --journal " + journal + " --port " + sim.port() + " --progress none");
    EXPECT_EQ(r.exit_code, 1) << r.err;
    sim.send_signal(SIGTERM);
    sim.wait(10);
  }
  EXPECT_FALSE(read_journal(journal).completed());
  {
    SimProcess sim(sim_args((dir.path() / "t3.csv").string()));
    const auto r = run_command(bin() + " resume --journal " + journal + " --port " + sim.port() + " --progress none");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    ASSERT_EQ(sim.wait(20), 0) << sim.stderr_text();
  }
  const JournalState state = read_journal(journal);
  EXPECT_TRUE(state.completed());
  EXPECT_EQ(state.segments, 3);
  const auto again = run_command(bin() + " resume --journal " + journal + " --port /dev/null");
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_NE(again.err.find("the job completed"), std::string::npos) << again.err;
}

}  // namespace
}  // namespace dnc

namespace dnc {
namespace {

// The simulator's own count (its report): at most 32 bytes after its XOFF, no overflow, program whole; one
// stream per rate, judged as it comes.
struct XoffStream {
  bool held = false;
  std::string why;  // what this stream showed
};

XoffStream stream_against_pacing_sim(int baud) {
  test_support::TempDir dir;
  const std::string text = dnc_test::finishing_program(500, 20);  // ~11 KB against a 4 KB buffer
  const std::string program = dir.write("PART.MPF", text).string();
  const std::string profile = machine_profile_with_buffer(dir, 4096);
  const std::string report = (dir.path() / "report.json").string();
  int stream_exit = -1, sim_exit = -1;
  std::string stream_err, sim_err;
  {
    // Execution at K x real time drains about 440 K B/s, 40% of the line: the buffer fills, XOFF/XON cycle.
    SimProcess sim({"--once", "--baud", std::to_string(baud), "--speed", baud == 38400 ? "3.5" : "10", "--report",
                    report, "--profile", profile});
    const auto r = run_command(bin() + " stream " + program + " --port " + sim.port() + " --baud " +
                               std::to_string(baud) + " --progress none --profile " + profile);
    stream_exit = r.exit_code;
    stream_err = r.err;
    if (stream_exit != 0) sim.send_signal(SIGTERM);  // an alarmed control does not end on its own
    sim_exit = sim.wait(60);
    sim_err = sim.stderr_text();
  }
  const std::string json = test_support::slurp(report);
  auto number = [&](const std::string& key) {
    const auto at = json.find("\"" + key + "\":");
    return at == std::string::npos ? -1L : std::stol(json.substr(at + key.size() + 3));
  };
  const long xoff = number("xoff_sent"), after = number("bytes_after_xoff_max"), overflows = number("overflows");
  const long received = number("bytes_received"), expected = static_cast<long>(text.size() + 1);
  XoffStream a;
  a.why = "stream exit " + std::to_string(stream_exit) + ", sim exit " + std::to_string(sim_exit) + ", " +
          std::to_string(xoff) + " XOFF, at most " + std::to_string(after) + " bytes after one (" +
          std::to_string(number("bytes_before_xoff_left_total")) + " before it left), " + std::to_string(overflows) +
          " overflows, " + std::to_string(received) + " of " + std::to_string(expected) + " bytes";
  if (stream_exit != 0) a.why += "; streamer: " + stream_err;
  if (sim_exit != 0) a.why += "; sim: " + sim_err;
  a.held = stream_exit == 0 && sim_exit == 0 && xoff >= 2 && overflows == 0 && received == expected && after >= 0 &&
           after <= 32;
  return a;
}

TEST(StreamAgainstSim, XoffHoldsWithAtMost32BytesAfterItAt38400And115200) {
  for (const int baud : {38400, 115200}) {
    const XoffStream a = stream_against_pacing_sim(baud);
    std::printf("sim at %d baud: %s\n", baud, a.why.c_str());
    EXPECT_TRUE(a.held) << baud << " baud: " << a.why;
  }
}

}  // namespace
}  // namespace dnc
