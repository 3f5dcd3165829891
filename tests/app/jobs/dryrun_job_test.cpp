// End to end: `spiraldnc dryrun` plans a generated mesh, streams it over a pty to the simulator (a separate
// process), verifies what the simulator executed, and reports; with a fault it resumes from the journal.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "common/atomic_file.h"
#include "common/profile_locator.h"
#include "dnc/journal/journal_reader.h"
#include "engine/mesh/height_field_mesh.h"
#include "engine/mesh/mesh_writer.h"
#include "support/temp_dir.h"

namespace {

using nlohmann::json;
using test_support::run_command;
using test_support::spiraldnc_binary;

json read_json(const std::filesystem::path& p) {
  std::ifstream in(p);
  return json::parse(in);
}

// z = height(x, y) over the square |x|, |y| <= half_width_mm (cells x cells), written to DIR/<name>.stl.
std::filesystem::path write_part(const test_support::TempDir& dir, const std::string& name, double half_width_mm,
                                 int cells, const engine::HeightFunction& height, const engine::CellFilter& keep = {}) {
  engine::GridSpec grid;
  grid.x_min_mm = grid.y_min_mm = -half_width_mm;
  grid.x_max_mm = grid.y_max_mm = half_width_mm;
  grid.cells_x = grid.cells_y = cells;
  const auto path = dir.path() / (name + ".stl");
  engine::write_mesh(engine::make_height_field_mesh(height, grid, keep), path);
  return path;
}

// A 40 mm gentle dome: quick to plan and stream.
std::filesystem::path write_dome(const test_support::TempDir& dir) {
  return write_part(dir, "dome", 20, 30,
                    [](double x, double y) { return std::sqrt(std::max(0.0, 6400.0 - x * x - y * y)) - 80.0; });
}

// A 40 mm saddle with a round hole: concave and convex at once, and an inner boundary.
std::filesystem::path write_holed_saddle(const test_support::TempDir& dir) {
  return write_part(
      dir, "holed-saddle", 20, 30, [](double x, double y) { return (x * x - y * y) / 160.0; },
      [](double x, double y) { return x * x + y * y > 36.0; });
}

// A 40 mm wave z = 3 sin(x/7) cos(y/9): crests, troughs and saddles, nothing like the dome or the saddle.
std::filesystem::path write_wave(const test_support::TempDir& dir) {
  return write_part(dir, "wave", 20, 30,
                    [](double x, double y) { return 3.0 * std::sin(x / 7.0) * std::cos(y / 9.0); });
}

// The bundled port profile with another baud rate, written into `dir`.
std::filesystem::path write_port_profile(const test_support::TempDir& dir, int baud) {
  std::string text = common::read_file(common::config_dir() / "ports" / "802d-default.toml");
  const std::string line = "baud = 19200";
  const auto at = text.find(line);
  EXPECT_NE(at, std::string::npos) << "the bundled port profile has no '" << line << "' line";
  if (at != std::string::npos) text.replace(at, line.size(), "baud = " + std::to_string(baud));
  const auto path = dir.path() / ("port-" + std::to_string(baud) + ".toml");
  common::write_file_atomically(path, text);
  return path;
}

void expect_part_verifies(const json& report) {
  const json& v = report.at("verify");
  // The dry run's own gouge criterion: the tolerance plus one unit of the program's last decimal.
  EXPECT_LE(v.at("max_overcut_mm").get<double>(), v.at("gouge_tolerance_mm").get<double>() + 0.001) << report.dump(2);
  EXPECT_EQ(v.at("rapid_cut_cells").get<int>(), 0);
  EXPECT_GE(v.at("coverage_pct").get<double>(), 99.9);
  EXPECT_LE(v.at("p99_undercut_mm").get<double>(), v.at("allowance_mm").get<double>());
  EXPECT_EQ(report.at("stream").at("overflows").get<int>(), 0);
  EXPECT_LE(report.at("stream").at("bytes_after_xoff_max").get<int>(), 32);
}

TEST(DryrunJob, UninterruptedJobVerifies) {
  test_support::TempDir dir;
  const auto mesh = write_dome(dir);
  const auto out = dir.path() / "out";
  const auto r = run_command(spiraldnc_binary() + " -q dryrun " + mesh.string() +
                             " --radius 3 --scallop 0.05 --baud 38400 --out " + out.string());
  ASSERT_TRUE(std::filesystem::exists(out / "dryrun.json")) << r.err;
  const json report = read_json(out / "dryrun.json");
  EXPECT_EQ(report.at("stream").at("sends").get<int>(), 1);
  expect_part_verifies(report);
  EXPECT_NE(r.out.find("verification"), std::string::npos);
  // Starvation is judged in the machine's time: a line that carries what the axes consume starves nothing,
  // whatever the speeded-up simulator saw.
  const json& stream = report.at("stream");
  ASSERT_TRUE(stream.contains("simulated_starvations"));
  if (stream.at("line_rate_warning").get<std::string>().empty()) {
    EXPECT_EQ(stream.at("starvations").get<int>(), 0);
  }
  EXPECT_NE(r.out.find("in the machine's time at 38400 baud"), std::string::npos) << r.out;
  for (const char* f : {"program.mpf", "trace.csv", "verify.json", "errormap.png", "plan.json"})
    EXPECT_TRUE(std::filesystem::exists(out / f)) << f;
}

TEST(DryrunJob, LineDropIsResumedAndThePartStillVerifies) {
  test_support::TempDir dir;
  const auto mesh = write_holed_saddle(dir);
  const auto out = dir.path() / "out";
  const auto r = run_command(spiraldnc_binary() + " -q dryrun " + mesh.string() +
                             " --radius 3 --scallop 0.05 --baud 38400 --fault drop-at-byte=9000 --out " + out.string());
  ASSERT_TRUE(std::filesystem::exists(out / "dryrun.json")) << r.err;
  const json report = read_json(out / "dryrun.json");
  EXPECT_EQ(report.at("stream").at("sends").get<int>(), 2) << "the drop must interrupt the first send";
  expect_part_verifies(report);
}

// The controller resets when block 1200 is due (buffer cleared, program aborted, position kept): the dry run
// must see the send end, resume from the journal at a line the control had not executed, and the part must
// verify as if nothing happened.
TEST(DryrunJob, ControllerResetIsResumedAndThePartStillVerifies) {
  constexpr std::size_t kResetBlock = 1200;
  test_support::TempDir dir;
  const auto mesh = write_wave(dir);
  const auto out = dir.path() / "out";
  const auto r =
      run_command(spiraldnc_binary() + " -q dryrun " + mesh.string() +
                  " --radius 3 --scallop 0.05 --baud 57600 --fault reset-at-block=" + std::to_string(kResetBlock) +
                  " --out " + out.string());
  ASSERT_TRUE(std::filesystem::exists(out / "dryrun.json")) << r.err;
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  const json report = read_json(out / "dryrun.json");
  expect_part_verifies(report);

  // As good as the uninterrupted job: the program as planned, verified on the same grid, leaves no less
  // material and cuts no deeper than what the reset and resumed controller executed.
  const json& v = report.at("verify");
  const auto planned_report = dir.path() / "planned-verify.json";
  const auto planned =
      run_command(spiraldnc_binary() + " -q verify " + mesh.string() + " " + (out / "program.mpf").string() +
                  " --radius 3 --scallop 0.05 --grid " + std::to_string(v.at("grid_mm").get<double>()) + " --report " +
                  planned_report.string());
  ASSERT_EQ(planned.exit_code, 0) << planned.err;
  const json p = read_json(planned_report);
  EXPECT_LE(v.at("max_undercut_mm").get<double>(), p.at("max_undercut_mm").get<double>() + 0.001) << v.dump(2);
  EXPECT_LE(v.at("max_overcut_mm").get<double>(), p.at("max_overcut_mm").get<double>() + 0.001) << v.dump(2);
  EXPECT_GE(v.at("within_allowance_pct").get<double>(), p.at("within_allowance_pct").get<double>() - 0.01);

  // The reset happened, on the first simulator, at the block asked for.
  const json sim1 = read_json(out / "sim-1.json");
  EXPECT_EQ(sim1.at("resets").get<int>(), 1) << sim1.dump(2);
  EXPECT_EQ(sim1.at("blocks_executed").get<std::size_t>(), kResetBlock - 1);
  EXPECT_TRUE(sim1.at("alarms").empty());

  // The first send was reported interrupted, and the job was resumed once and then completed.
  const json& stream = report.at("stream");
  EXPECT_EQ(stream.at("sends").get<int>(), 2);
  ASSERT_EQ(stream.at("interruptions").size(), 1u) << stream.dump(2);
  EXPECT_EQ(stream.at("interruptions")[0].at("send").get<int>(), 1);
  EXPECT_NE(stream.at("interruptions")[0].at("status").get<std::string>(), "completed");
  EXPECT_NE(r.out.find("interrupted     send 1"), std::string::npos) << r.out;

  // The journal: two segments, the resume restarting part-way, at or before the first block the reset threw
  // away (lines are blocks: the program has no empty lines), and completed.
  const dnc::JournalState journal = dnc::read_journal(out / "job.journal");
  EXPECT_EQ(journal.segments, 2);
  EXPECT_EQ(journal.segment.index, 1);
  EXPECT_GT(journal.segment.restart_block, 1u);
  EXPECT_LE(journal.segment.restart_block, kResetBlock);
  EXPECT_TRUE(journal.completed());
}

// The line-rate warning judges the rate the dry run streams at (--baud), not the port profile's baud.
TEST(DryrunJob, LineRateWarningJudgesTheBaudOfTheDryRun) {
  test_support::TempDir dir;
  const auto mesh = write_part(dir, "cap", 8, 8, [](double x, double y) { return -(x * x + y * y) / 100.0; });
  const auto slow_port = write_port_profile(dir, 1200);
  const std::string plan_options = " --radius 3 --scallop 0.05 --port-profile " + slow_port.string();

  // Premise: at the profile's 1200 baud the line cannot keep up, and `plan` says so.
  const auto planned = run_command(spiraldnc_binary() + " plan " + mesh.string() + plan_options + " -o " +
                                   (dir.path() / "cap.mpf").string());
  ASSERT_EQ(planned.exit_code, 0) << planned.err;
  ASSERT_NE((planned.out + planned.err).find("(1200 baud)"), std::string::npos) << planned.out << planned.err;

  // The dry run streams at 115200 baud, which keeps up: no warning.
  const auto out = dir.path() / "out";
  const auto r = run_command(spiraldnc_binary() + " -q dryrun " + mesh.string() + plan_options +
                             " --baud 115200 --out " + out.string());
  ASSERT_TRUE(std::filesystem::exists(out / "dryrun.json")) << r.err;
  const json report = read_json(out / "dryrun.json");
  EXPECT_EQ(report.at("stream").at("baud").get<int>(), 115200);
  EXPECT_EQ(report.at("stream").at("line_rate_warning").get<std::string>(), "") << report.at("stream").dump(2);
  EXPECT_EQ(r.out.find("line rate"), std::string::npos) << r.out;
  EXPECT_EQ((r.out + r.err).find("1200 baud"), std::string::npos) << r.out << r.err;
}

TEST(DryrunJob, MissingMeshIsInputError) {
  test_support::TempDir dir;
  const auto r = run_command(spiraldnc_binary() + " dryrun " + (dir.path() / "none.stl").string() + " --out " +
                             (dir.path() / "out").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("none.stl"), std::string::npos) << r.err;
}

}  // namespace
