// `spiraldnc run`: plan in-process and stream straight to the port, here the simulator on a pty (a separate
// process, as the mill would be); the program and its journal land side by side.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "engine/mesh/height_field_mesh.h"
#include "engine/mesh/mesh_writer.h"
#include "support/pty_sim.h"
#include "support/temp_dir.h"

namespace {

TEST(RunCommand, PlansAndStreamsToTheControlWithAJournal) {
  test_support::TempDir dir;
  engine::GridSpec grid;
  grid.x_min_mm = grid.y_min_mm = -15;
  grid.x_max_mm = grid.y_max_mm = 15;
  grid.cells_x = grid.cells_y = 20;
  const auto mesh = dir.path() / "plate.stl";
  engine::write_mesh(engine::make_height_field_mesh([](double x, double) { return 0.05 * x; }, grid), mesh);
  const auto program = dir.path() / "plate.mpf", report = dir.path() / "sim.json";
  test_support::SimProcess sim({"--once", "--baud", "38400", "--speed", "50", "--report", report.string()});
  const auto r = test_support::run_command(test_support::spiraldnc_binary() + " -q run " + mesh.string() + " --port " +
                                           sim.port() + " --baud 38400 --radius 3 --scallop 0.05 -o " +
                                           program.string() + " --progress none --parity none --check strict");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  ASSERT_EQ(sim.wait(60), 0) << sim.stderr_text();
  std::ifstream in(report);
  const auto state = nlohmann::json::parse(in);
  EXPECT_EQ(state["state"], "done");
  EXPECT_EQ(state["overflows"], 0);
  EXPECT_TRUE(state["alarms"].empty());
  EXPECT_GT(state["motion_blocks"].get<int>(), 100);
  EXPECT_TRUE(std::filesystem::exists(program));
  EXPECT_TRUE(std::filesystem::exists(program.string() + ".journal")) << "the journal sits beside the program";
}

TEST(RunCommand, MissingPortIsUsageError) {
  const auto r = test_support::run_command(test_support::spiraldnc_binary() + " run x.stl --scallop 0.05");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--port"), std::string::npos) << r.err;
}

}  // namespace
