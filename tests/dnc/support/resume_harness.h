#pragma once
// What the resume tests share (header-only): the simulator's trace, a streamed run without a fault, a run
// dropped at a byte, a resume on a fresh control, and the check that a resumed run is the original program
// from its restart line, entered from the safe height.
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "support/profile_files.h"
#include "support/pty_sim.h"
#include "support/temp_dir.h"

namespace dnc {

struct Row {
  std::size_t block;
  double x, y, z, feed;
};

inline std::vector<Row> read_trace(const std::string& path) {
  std::istringstream in(test_support::slurp(path));
  std::vector<Row> rows;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    Row r{};
    if (std::sscanf(line.c_str(), "%zu,%lf,%lf,%lf,%lf", &r.block, &r.x, &r.y, &r.z, &r.feed) == 5) rows.push_back(r);
  }
  return rows;
}

// The bundled machine profile with a reload buffer of `buffer_bytes` (a control whose buffer its owner set),
// so a short program is several buffers long and resumes restart inside it.
inline std::string machine_profile_with_buffer(const test_support::TempDir& dir, std::size_t buffer_bytes) {
  return test_support::bundled_profile_with(dir, "machines/siemens-802d.toml",
                                            {{"size_bytes", std::to_string(buffer_bytes)}}, "machine.toml");
}

inline std::vector<std::string> sim_args(const std::string& trace, const std::string& fault = "",
                                         const std::string& profile = "") {
  std::vector<std::string> args{"--once", "--baud", "115200", "--speed", "400", "--trace", trace};
  if (!fault.empty()) args.insert(args.end(), {"--fault", fault});
  if (!profile.empty()) args.insert(args.end(), {"--profile", profile});
  return args;
}

inline const std::string& bin() {
  static const std::string b = test_support::spiraldnc_binary();
  return b;
}

// The trace of `program` streamed without a fault: what a resumed run is compared with.
inline std::vector<Row> uninterrupted_run(const test_support::TempDir& dir, const std::string& program,
                                          const std::string& profile) {
  const std::string trace = (dir.path() / "reference.csv").string();
  test_support::SimProcess sim(sim_args(trace, "", profile));
  const auto r =
      test_support::run_command(bin() + " stream " + program + " --journal " + (dir.path() / "ref.journal").string() +
                                " --port " + sim.port() + " --baud 115200 --progress none --profile " + profile);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(sim.wait(20), 0) << sim.stderr_text();
  return read_trace(trace);
}

// `spiraldnc resume --journal` against a fresh control writing `trace`; true when both end well.
inline bool resume_on_a_fresh_control(const std::string& journal, const std::string& trace,
                                      const std::string& profile) {
  test_support::SimProcess sim(sim_args(trace, "", profile));
  const auto r = test_support::run_command(bin() + " resume --journal " + journal + " --port " + sim.port() +
                                           " --progress none --profile " + profile);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const int sim_exit = sim.wait(20);
  EXPECT_EQ(sim_exit, 0) << sim.stderr_text();
  return r.exit_code == 0 && sim_exit == 0;
}

// Runs the first send with the line dropped after `drop_at` bytes; returns the last executed line.
inline std::size_t stream_and_drop(const std::string& program, const std::string& journal, std::size_t drop_at,
                                   const std::string& trace, const std::string& profile = "") {
  test_support::SimProcess sim(sim_args(trace, "drop-at-byte=" + std::to_string(drop_at), profile));
  const auto r =
      test_support::run_command(bin() + " stream " + program + " --journal " + journal + " --port " + sim.port() +
                                " --baud 115200 --progress none" + (profile.empty() ? "" : " --profile " + profile));
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("resume with: spiraldnc resume --journal"), std::string::npos) << r.err;
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // let the control run its buffer dry
  sim.send_signal(SIGTERM);
  sim.wait(10);
  std::size_t last = 0;
  for (const Row& row : read_trace(trace)) last = std::max(last, row.block);
  return last;
}

inline void expect_resumed_run_matches(const std::vector<Row>& reference, const std::vector<Row>& resumed,
                                       std::size_t restart_line, double safe_z, double plunge_feed) {
  ASSERT_GE(resumed.size(), 1u);
  // The preamble's first move is the retract to the safe height, at rapid, before any XY motion.
  EXPECT_DOUBLE_EQ(resumed[0].z, safe_z);
  EXPECT_EQ(resumed[0].feed, 0.0);
  std::optional<Row> before;
  for (const Row& row : reference)
    if (row.block < restart_line) before = row;
  std::size_t preamble_moves = 1;  // restart before the program's first move: the retract only
  if (before) {
    preamble_moves = 3;
    ASSERT_GE(resumed.size(), 3u);
    EXPECT_NEAR(resumed[1].x, before->x, 1e-3);  // then XY above the re-entry point
    EXPECT_NEAR(resumed[1].y, before->y, 1e-3);
    EXPECT_DOUBLE_EQ(resumed[1].z, safe_z);
    EXPECT_NEAR(resumed[2].z, before->z, 1e-3);  // then the plunge at the plunge feed
    EXPECT_NEAR(resumed[2].x, before->x, 1e-3);
    EXPECT_EQ(resumed[2].feed, plunge_feed);
  }
  std::vector<Row> expected;
  for (const Row& row : reference)
    if (row.block >= restart_line) expected.push_back(row);
  ASSERT_EQ(resumed.size() - preamble_moves, expected.size()) << "restart line " << restart_line;
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const Row& got = resumed[i + preamble_moves];
    EXPECT_NEAR(got.x, expected[i].x, 1e-3) << i;
    EXPECT_NEAR(got.y, expected[i].y, 1e-3) << i;
    EXPECT_NEAR(got.z, expected[i].z, 1e-3) << i;
    EXPECT_EQ(got.feed, expected[i].feed) << i;
    EXPECT_EQ(got.block - resumed[preamble_moves].block, expected[i].block - expected[0].block) << i;
  }
}

}  // namespace dnc
