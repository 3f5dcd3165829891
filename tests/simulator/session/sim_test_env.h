#pragma once
// Shared set-up of the simulator's process tests: profiles with a small buffer or a short data timeout,
// the report as JSON, the trace as rows, and the moves a program really contains (engine's reader).
// Header-only: tests/support/ is compiled into every suite, and these need engine and nlohmann_json.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "engine/gcode/program_reader.h"
#include "engine/core/vec3.h"
#include "support/profile_files.h"
#include "support/pty_sim.h"
#include "support/temp_dir.h"

namespace sim_test {

struct TraceRow {
  std::size_t block = 0;
  engine::Vec3 p;
  double feed = 0;
};

inline std::string machine_profile(const test_support::TempDir& dir, std::size_t size_bytes, std::size_t xoff_below,
                                   std::size_t xon_above, double data_timeout_s) {
  return test_support::bundled_profile_with(dir, "machines/siemens-802d.toml",
                                            {{"size_bytes", std::to_string(size_bytes)},
                                             {"xoff_free_below_bytes", std::to_string(xoff_below)},
                                             {"xon_free_above_bytes", std::to_string(xon_above)},
                                             {"data_timeout_s", std::to_string(data_timeout_s)}},
                                            "machine.toml");
}

inline std::string port_profile(const test_support::TempDir& dir, bool start_with_xon) {
  return test_support::bundled_profile_with(dir, "ports/802d-default.toml",
                                            {{"start_with_xon", start_with_xon ? "true" : "false"}}, "port.toml");
}

inline nlohmann::json read_report(const std::string& path) {
  const std::string text = test_support::slurp(path);
  if (text.empty()) return nlohmann::json::object();
  return nlohmann::json::parse(text);
}

inline std::vector<TraceRow> read_trace(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::vector<TraceRow> rows;
  if (!std::getline(in, line)) return rows;
  EXPECT_EQ(line, "block,x,y,z,feed_mm_min");
  while (std::getline(in, line)) {
    TraceRow r;
    char c;
    std::istringstream s(line);
    s >> r.block >> c >> r.p.x >> c >> r.p.y >> c >> r.p.z >> c >> r.feed;
    rows.push_back(r);
  }
  return rows;
}

inline std::vector<TraceRow> program_moves(const std::string& program) {
  // engine's reader gives the moves; its observer, called once per validated block, names their lines.
  struct Collector : engine::MoveSink {
    std::vector<TraceRow> rows;
    void move(const engine::Move& m) override { rows.push_back({0, m.end_tip_mm, m.feed_mm_per_min}); }
  } sink;
  std::size_t named = 0;
  std::istringstream in(program);
  const auto name = [&](const engine::Block& b, const engine::ModalState&, std::size_t) {
    while (named < sink.rows.size()) sink.rows[named++].block = b.line_number;
  };
  const auto result = engine::read_program(in, sink, {}, name);
  EXPECT_TRUE(result.ok());
  return sink.rows;
}

}  // namespace sim_test
