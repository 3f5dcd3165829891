// End to end: `spiraldnc dryrun` plans a generated mesh, streams it over a pty to the simulator (a separate
// process), verifies what the simulator executed, and reports; with a fault it resumes from the journal.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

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

// A 40 mm gentle dome: quick to plan and stream.
std::filesystem::path write_dome(const test_support::TempDir& dir) {
  engine::GridSpec grid;
  grid.x_min_mm = grid.y_min_mm = -20;
  grid.x_max_mm = grid.y_max_mm = 20;
  grid.cells_x = grid.cells_y = 30;
  const auto mesh = engine::make_height_field_mesh(
      [](double x, double y) { return std::sqrt(std::max(0.0, 6400.0 - x * x - y * y)) - 80.0; }, grid);
  const auto path = dir.path() / "dome.stl";
  engine::write_mesh(mesh, path);
  return path;
}

// A 40 mm saddle with a round hole: concave and convex at once, and an inner boundary.
std::filesystem::path write_holed_saddle(const test_support::TempDir& dir) {
  engine::GridSpec grid;
  grid.x_min_mm = grid.y_min_mm = -20;
  grid.x_max_mm = grid.y_max_mm = 20;
  grid.cells_x = grid.cells_y = 30;
  const auto mesh = engine::make_height_field_mesh([](double x, double y) { return (x * x - y * y) / 160.0; }, grid,
                                                   [](double x, double y) { return x * x + y * y > 36.0; });
  const auto path = dir.path() / "holed-saddle.stl";
  engine::write_mesh(mesh, path);
  return path;
}

void expect_part_verifies(const json& report) {
  const json& v = report.at("verify");
  EXPECT_LE(v.at("max_overcut_mm").get<double>(), 0.0025) << report.dump(2);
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
  const auto r = run_command(spiraldnc_binary() + " -q dryrun " + mesh.string() + " --radius 3 --scallop 0.05 --baud 38400 --out " +
                             out.string());
  ASSERT_TRUE(std::filesystem::exists(out / "dryrun.json")) << r.err;
  const json report = read_json(out / "dryrun.json");
  EXPECT_EQ(report.at("stream").at("sends").get<int>(), 1);
  expect_part_verifies(report);
  EXPECT_NE(r.out.find("verification"), std::string::npos);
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

TEST(DryrunJob, MissingMeshIsInputError) {
  test_support::TempDir dir;
  const auto r = run_command(spiraldnc_binary() + " dryrun " + (dir.path() / "none.stl").string() + " --out " +
                             (dir.path() / "out").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("none.stl"), std::string::npos) << r.err;
}

}  // namespace
