// The planning job shared by `plan`, `run` and `dryrun`: what it writes, and the line-rate warning judged at
// the baud rate the program will be streamed at.
#include "app/jobs/plan_job.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <limits>

#include "common/error.h"
#include "engine/gcode/program_reader.h"
#include "engine/mesh/height_field_mesh.h"
#include "engine/mesh/mesh_loader.h"
#include "engine/mesh/mesh_writer.h"
#include "engine/verify/verify_run.h"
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

// Each bad use of --rings, --overrun, --links and the contour strategy is refused with one line naming the flag, before
// anything is written.
TEST(PlanJob, RingsOverrunAndLinksOutsideTheirStrategyOrRangeAreInputErrors) {
  test_support::TempDir dir;
  struct Case {
    const char* what;
    void (*set)(app::PlanJobArgs&);
    const char* says;
  };
  const Case cases[] = {
      {"rings with paper mode",
       [](app::PlanJobArgs& a) { a.strategy = "vertex-spiral", a.rings = true, a.mode = "paper"; }, "--rings needs"},
      {"rings without coarsening",
       [](app::PlanJobArgs& a) { a.strategy = "vertex-spiral", a.rings = true, a.no_coarsen = true; }, "--rings needs"},
      {"rings with parallel", [](app::PlanJobArgs& a) { a.rings = true, a.strategy = "parallel"; }, "--rings needs"},
      {"overrun with spiral", [](app::PlanJobArgs& a) { a.overrun_mm = 1.0; }, "--overrun needs"},
      {"negative overrun", [](app::PlanJobArgs& a) { a.strategy = "parallel", a.overrun_mm = -1.0; },
       "--overrun -1 mm"},
      {"overrun at r", [](app::PlanJobArgs& a) { a.strategy = "parallel", a.overrun_mm = 3.0; }, "--overrun 3 mm"},
      {"unknown link style", [](app::PlanJobArgs& a) { a.links = "hop"; }, "--links 'hop'"},
      {"surface links with parallel", [](app::PlanJobArgs& a) { a.links = "surface", a.strategy = "parallel"; },
       "--links surface needs"},
      {"surface links with contour", [](app::PlanJobArgs& a) { a.links = "surface", a.strategy = "contour"; },
       "--links surface needs"},
      {"rings with contour", [](app::PlanJobArgs& a) { a.rings = true, a.strategy = "contour"; }, "--rings needs"},
      {"contour in paper mode", [](app::PlanJobArgs& a) { a.strategy = "contour", a.mode = "paper"; },
       "--strategy contour needs --mode exact"},
      {"zero link length",
       [](app::PlanJobArgs& a) { a.strategy = "vertex-spiral", a.links = "surface", a.link_max_mm = 0.0; },
       "--link-max 0"},
      {"surface links with the spiral", [](app::PlanJobArgs& a) { a.links = "surface"; }, "--links surface needs"},
      {"rings with the spiral", [](app::PlanJobArgs& a) { a.rings = true; }, "--rings needs"},
      {"link length without links", [](app::PlanJobArgs& a) { a.link_max_mm = 8.0; }, "--link-max needs"},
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

// Verifies the program `args` wrote against its mesh with the stock top `stock_mm` above the part.
engine::VerifyResult verify_written(const app::PlanJobArgs& args, double stock_mm) {
  const engine::LoadedMesh design = engine::load_mesh(args.mesh);
  engine::VerifyRequest request;
  request.radius_mm = *args.radius_mm;
  request.allowance_mm = 0.08;
  request.grid_mm = 0.1;
  request.stock_mm = stock_mm;
  engine::ReadOptions read;
  read.start_tip_mm = engine::verify_start_tip_mm(design.mesh, request);
  return engine::verify_moves(design.mesh, request, [&](engine::MoveSink& sink) {
    engine::read_program_file_or_throw(args.output, sink, read);
  });
}

// With --stock the entries rapid down to the profile's approach clearance (1 mm) above the stock top and plunge
// from there: less feed and time, and no rapid through the stock the plan was told of. A Z-map given a higher
// stock than the plan was sees those rapids cut it (the descent is real, and the stock matters).
TEST(PlanJob, StockTopLetsEntriesRapidDownToTheApproachHeight) {
  test_support::TempDir dir;
  app::PlanJobArgs unknown = cap_job(dir);
  unknown.output = (dir.path() / "unknown.mpf").string();
  const app::PlanJobResult from_safe = app::run_plan_job(unknown);

  app::PlanJobArgs known = cap_job(dir);
  known.output = (dir.path() / "known.mpf").string();
  known.stock_mm = 0.5;
  const app::PlanJobResult from_approach = app::run_plan_job(known);

  // The cap's top is Z 0 and the profile's safe Z 10: each entry plunges 10 - 1.5 = 8.5 mm less at feed.
  const double entries = static_cast<double>(from_safe.summary.retracts + 1);
  EXPECT_EQ(from_safe.summary.retracts, from_approach.summary.retracts);
  EXPECT_NEAR(from_safe.summary.feed_length_mm - from_approach.summary.feed_length_mm, 8.5 * entries, 0.01);
  EXPECT_LT(from_approach.summary.machining_time_s, from_safe.summary.machining_time_s);
  std::ifstream program(known.output);
  const std::string text((std::istreambuf_iterator<char>(program)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find(";stock top Z0.5: entries rapid to Z1.5, then plunge"), std::string::npos)
      << "the program says what its rapids below the safe height assume";

  EXPECT_EQ(verify_written(unknown, 0.5).stats.rapid_cut_cells, 0u);
  const engine::VerifyResult as_planned = verify_written(known, 0.5);
  EXPECT_EQ(as_planned.stats.rapid_cut_cells, 0u);
  EXPECT_LE(as_planned.stats.max_overcut_mm, as_planned.stats.gouge_tolerance_mm);
  EXPECT_GT(verify_written(known, 2.0).stats.rapid_cut_cells, 0u) << "the rapids stop 1 mm above the 0.5 mm stock";
}

// The bundled sample traps its Former Point 53 times; with surface links most of those corner escapes feed over
// the cut surface instead of retracting: fewer retracts, less cutting and machining time, and the part comes out
// the same (no gouge, no rapid through the stock, no more material left).
TEST(PlanJob, SurfaceLinksReplaceMostRetractsOfTheSampleWithoutChangingTheCut) {
  test_support::TempDir dir;
  auto sample_job = [&](const std::string& links) {
    app::PlanJobArgs a;
    a.mesh = std::string(SPIRALDNC_SOURCE_DIR) + "/data/sample-part.stl";
    a.output = (dir.path() / (links + ".mpf")).string();
    a.radius_mm = 4;
    a.scallop_mm = 0.05;
    a.port = "802d-115200";
    a.strategy = "vertex-spiral";
    a.links = links;
    return a;
  };
  const app::PlanJobArgs retract_args = sample_job("retract"), link_args = sample_job("surface");
  const engine::PlanSummary retract = app::run_plan_job(retract_args).summary;
  const engine::PlanSummary linked = app::run_plan_job(link_args).summary;
  EXPECT_EQ(retract.surface_links, 0u);
  EXPECT_EQ(linked.corner_escapes, retract.corner_escapes);  // the same rows
  EXPECT_GE(linked.surface_links, retract.corner_escapes / 2);
  EXPECT_EQ(linked.retracts + linked.surface_links, retract.retracts);
  EXPECT_LT(linked.feed_length_mm, retract.feed_length_mm);
  EXPECT_LT(linked.machining_time_s, 0.8 * retract.machining_time_s);
  EXPECT_LE(linked.surface_link_mm, 16.0 * linked.surface_links);  // 4 x the radius each at most

  const engine::VerifyResult before = verify_written(retract_args, 0.5), after = verify_written(link_args, 0.5);
  EXPECT_EQ(after.stats.rapid_cut_cells, 0u);
  EXPECT_LE(after.stats.max_overcut_mm, after.stats.gouge_tolerance_mm);
  EXPECT_LE(after.stats.max_undercut_normal_mm, before.stats.max_undercut_normal_mm + 1e-9);
  EXPECT_EQ(after.stats.coverage_pct, 100.0);
}

// A stock top that is negative, not a number, or leaves no room below the safe height is refused in one line.
TEST(PlanJob, BadStockIsAnInputErrorNamingTheFlag) {
  test_support::TempDir dir;
  const std::pair<double, const char*> cases[] = {
      {-0.5, "--stock -0.5"},
      {std::numeric_limits<double>::quiet_NaN(), "--stock nan"},
      {9.5, "is not below --safe-z"},  // with --safe-z 10: 0 + 9.5 + 1 >= 10
  };
  for (const auto& [stock, says] : cases) {
    app::PlanJobArgs args = cap_job(dir);
    args.stock_mm = stock;
    args.safe_z_mm = 10;  // without it the safe height stands above the stock top
    try {
      app::run_plan_job(args);
      ADD_FAILURE() << "no error for --stock " << stock;
    } catch (const common::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    }
    EXPECT_FALSE(std::filesystem::exists(args.output)) << "nothing written for --stock " << stock;
  }
}

}  // namespace
