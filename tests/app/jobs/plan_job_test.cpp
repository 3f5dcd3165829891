// The planning job shared by `plan`, `run` and `dryrun`: what it writes, and the line-rate warning judged at
// the baud rate the program will be streamed at.
#include "app/jobs/plan_job.h"

#include <gtest/gtest.h>

#include <limits>

#include "common/error.h"
#include "engine/mesh/height_field_mesh.h"
#include "engine/mesh/mesh_writer.h"
#include "support/temp_dir.h"

namespace {

// A 16 mm shallow cap: plans in a fraction of a second.
app::PlanJobArgs cap_job(const test_support::TempDir& dir) {
  engine::GridSpec grid;
  grid.x_min_mm = grid.y_min_mm = -8;
  grid.x_max_mm = grid.y_max_mm = 8;
  grid.cells_x = grid.cells_y = 8;
  const auto mesh = dir.path() / "cap.stl";
  engine::write_mesh(engine::make_height_field_mesh([](double x, double y) { return -(x * x + y * y) / 100.0; }, grid),
                     mesh);
  app::PlanJobArgs args;
  args.mesh = mesh.string();
  args.output = (dir.path() / "cap.mpf").string();
  args.radius_mm = 3;
  args.scallop_mm = 0.05;
  args.port = "802d-115200";
  return args;
}

TEST(PlanJob, WritesTheProgramAndItsSidecar) {
  test_support::TempDir dir;
  const app::PlanJobArgs args = cap_job(dir);
  const app::PlanJobResult result = app::run_plan_job(args);
  EXPECT_GT(result.summary.cl_points, 0u);
  EXPECT_GT(result.summary.program_blocks, 0u);
  EXPECT_EQ(std::filesystem::file_size(args.output), result.summary.program_bytes);
  EXPECT_TRUE(std::filesystem::exists(args.output + ".resume.json"));
}

TEST(PlanJob, LineRateWarningJudgesTheStreamingBaudNotTheProfiles) {
  test_support::TempDir dir;
  app::PlanJobArgs args = cap_job(dir);

  // The profile's 115200 baud keeps up with the feed.
  const app::PlanJobResult fast = app::run_plan_job(args);
  EXPECT_EQ(fast.port.baud, 115200);
  EXPECT_EQ(fast.line_rate_warning, "");

  // Streamed at 1200 baud it cannot, and the warning names the rate the program will be sent at.
  args.baud = 1200;
  const app::PlanJobResult slow = app::run_plan_job(args);
  EXPECT_EQ(slow.port.baud, 1200);
  EXPECT_NE(slow.line_rate_warning.find("(1200 baud)"), std::string::npos) << slow.line_rate_warning;
}

TEST(PlanJob, NonStandardBaudIsInputError) {
  test_support::TempDir dir;
  app::PlanJobArgs args = cap_job(dir);
  args.baud = 12345;
  try {
    app::run_plan_job(args);
    FAIL() << "no error for --baud 12345";
  } catch (const common::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--baud 12345"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(args.output)) << "nothing is planned after a bad argument";
}

// Each bad use of --rings and --overrun is refused with one line naming the flag, before anything is written.
TEST(PlanJob, RingsAndOverrunOutsideTheirStrategyOrRangeAreInputErrors) {
  test_support::TempDir dir;
  struct Case {
    const char* what;
    void (*set)(app::PlanJobArgs&);
    const char* says;
  };
  const Case cases[] = {
      {"rings with paper mode", [](app::PlanJobArgs& a) { a.rings = true, a.mode = "paper"; }, "--rings needs"},
      {"rings without coarsening", [](app::PlanJobArgs& a) { a.rings = true, a.no_coarsen = true; }, "--rings needs"},
      {"rings with parallel", [](app::PlanJobArgs& a) { a.rings = true, a.strategy = "parallel"; }, "--rings needs"},
      {"overrun with spiral", [](app::PlanJobArgs& a) { a.overrun_mm = 1.0; }, "--overrun needs"},
      {"negative overrun", [](app::PlanJobArgs& a) { a.strategy = "parallel", a.overrun_mm = -1.0; }, "--overrun -1 mm"},
      {"overrun at r", [](app::PlanJobArgs& a) { a.strategy = "parallel", a.overrun_mm = 3.0; }, "--overrun 3 mm"},
      {"NaN overrun",
       [](app::PlanJobArgs& a) { a.strategy = "parallel", a.overrun_mm = std::numeric_limits<double>::quiet_NaN(); },
       "--overrun nan mm"},
  };
  for (const Case& c : cases) {
    app::PlanJobArgs args = cap_job(dir);
    c.set(args);
    try {
      app::run_plan_job(args);
      ADD_FAILURE() << "no error for " << c.what;
    } catch (const common::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(c.says), std::string::npos) << c.what << ": " << e.what();
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << c.what << ": one line";
    }
    EXPECT_FALSE(std::filesystem::exists(args.output)) << c.what << ": nothing written";
  }
  // Within range it plans (0.9 r = 2.7 mm for the 3 mm ball).
  app::PlanJobArgs ok = cap_job(dir);
  ok.strategy = "parallel";
  ok.overrun_mm = 2.7;
  EXPECT_GT(app::run_plan_job(ok).summary.cl_points, 0u);
}

}  // namespace
