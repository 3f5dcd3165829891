// `spiraldnc plan`: a program and a report from a mesh file; every bad argument a one-line exit 2.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "engine/mesh/height_field_mesh.h"
#include "engine/mesh/mesh_writer.h"
#include "support/temp_dir.h"

namespace {

using test_support::run_command;
using test_support::spiraldnc_binary;

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class PlanCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    stl_ = dir_.path() / "dome.stl";
    engine::write_mesh(engine::make_named_surface("dome", 16), stl_);
  }
  std::string plan(const std::string& args) const {
    return spiraldnc_binary() + " -q plan " + stl_.string() + " " + args;
  }
  test_support::TempDir dir_;
  std::filesystem::path stl_;
};

TEST_F(PlanCommand, WritesAnMpfProgramAndAJsonReport) {
  const auto program = dir_.path() / "dome_part.mpf", report = dir_.path() / "plan.json";
  const auto r = run_command(plan("-o " + program.string() + " --radius 4 --scallop 0.3 --report " + report.string() +
                                  " --feed 1200 --spindle 9000 --safe-z 15"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string text = slurp(program);
  EXPECT_EQ(text.rfind("%_N_DOME_PART_MPF\n;$PATH=/_N_MPF_DIR\n", 0), 0u) << text.substr(0, 80);
  EXPECT_NE(text.find("S9000 M3"), std::string::npos);
  EXPECT_NE(text.find("F1200"), std::string::npos);
  EXPECT_NE(text.find(";RESUME 0"), std::string::npos);
  EXPECT_NE(text.find("M30"), std::string::npos);
  const auto j = nlohmann::json::parse(slurp(report));
  for (const char* key :
       {"triangles_in", "cl_points", "feed_length_mm", "rapid_length_mm", "retracts", "corner_escapes",
        "max_step_over_interval", "machining_time_s", "seconds", "peak_memory_mb", "rows", "area_left_out_mm2"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["triangles_in"], 512);
  EXPECT_GT(j["cl_points"].get<int>(), 100);
  EXPECT_LE(j["max_step_over_interval"].get<double>(), 1.0 + 1e-9);
  EXPECT_EQ(j["strategy"], "spiral");
  EXPECT_EQ(j["mode"], "exact");
  EXPECT_EQ(j["curvature"], "principal");
}

// The same mesh gives the same program, byte for byte, on one thread or several, run after run: the parallel
// stages share their work out differently each time, and nothing of that may reach the tool path (the coverage
// spurs, taken in an order fixed by the faces, are where it once did).
TEST(PlanThreads, TheProgramIsTheSameOnAnyNumberOfThreads) {
  test_support::TempDir dir;
  const auto stl = dir.path() / "dome.stl";
  engine::write_mesh(engine::make_named_surface("dome", 120), stl);
  std::vector<std::string> programs, feeds;
  for (const char* threads : {"1", "2", "2", "3"}) {
    const auto out = dir.path() / threads;
    std::filesystem::create_directories(out);
    const auto r =
        run_command(spiraldnc_binary() + " -q plan " + stl.string() + " -o " + (out / "p.mpf").string() +
                    " --radius 4 --scallop 0.05 --threads " + threads + " --report " + (out / "r.json").string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto report = nlohmann::json::parse(slurp(out / "r.json"));
    ASSERT_GT(report["coverage_spurs"].get<int>(), 0);
    programs.push_back(slurp(out / "p.mpf"));
    feeds.push_back(report["feed_length_mm"].dump());
  }
  for (std::size_t k = 1; k < programs.size(); ++k) {
    EXPECT_EQ(programs[k], programs[0]) << k;
    EXPECT_EQ(feeds[k], feeds[0]) << k;
  }
}

// A part 60 mm tall plans with default options: the safe height is its top plus the profile's clearance
// (10 mm), not the profile's Z; a machine whose Z travel cannot hold that is a clear exit 2.
TEST_F(PlanCommand, ATallPartPlansWithDefaultOptionsAndItsSafeHeightClearsItsTop) {
  const auto tall = dir_.path() / "figure.stl", program = dir_.path() / "figure.mpf";
  engine::write_mesh(engine::make_named_surface("closed-figure", 24), tall);
  const std::string base = spiraldnc_binary() + " -q plan " + tall.string() + " --scallop 0.5 -o " + program.string();
  const auto r = run_command(base);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string text = slurp(program);
  EXPECT_NE(text.find(" G0 Z70\n"), std::string::npos) << "top 60 + clearance 10";
  std::string profile = slurp(std::filesystem::path(SPIRALDNC_SOURCE_DIR) / "config/machines/siemens-802d.toml");
  profile.replace(profile.find("z_max_mm = 150.0"), 16, "z_max_mm = 65.0");
  const auto short_z = dir_.path() / "short-z.toml";
  std::ofstream(short_z) << profile;
  const auto refused = run_command(base + " --profile " + short_z.string());
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find("Z travel"), std::string::npos) << refused.err;
}

TEST_F(PlanCommand, ParallelStrategy) {
  const auto program = dir_.path() / "p.mpf", report = dir_.path() / "p.json";
  const auto r = run_command(
      plan("-o " + program.string() + " --radius 4 --scallop 0.3 --strategy parallel --report " + report.string()));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(slurp(report));
  EXPECT_EQ(j["strategy"], "parallel");
  EXPECT_GT(j["rows"].get<int>(), 10);
}

TEST_F(PlanCommand, ContourStrategyReportsItsLevelsAndSpurs) {
  const auto program = dir_.path() / "c.mpf", report = dir_.path() / "c.json";
  const auto r = run_command(
      plan("-o " + program.string() + " --radius 4 --scallop 0.3 --strategy contour --report " + report.string()));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(slurp(report));
  EXPECT_EQ(j["strategy"], "contour");
  EXPECT_GT(j["levels"].get<int>(), 3);
  EXPECT_TRUE(j.contains("coverage_spurs"));
  EXPECT_EQ(j["coverage_left"].get<int>(), 0);
  EXPECT_EQ(j["rows"].get<int>(), j["levels"].get<int>());  // one loop a level on the dome
  EXPECT_LE(j["max_step_over_interval"].get<double>(), 1.0 + 1e-9);
  EXPECT_NE(slurp(program).find("M30"), std::string::npos);
}

TEST_F(PlanCommand, StopAfterSubdivideExportsTheOffsetMesh) {
  const auto ply = dir_.path() / "offset.ply";
  const auto r = run_command(plan("--radius 4 --scallop 0.3 --stop-after subdivide --export-offset " + ply.string()));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(ply));
  EXPECT_GT(std::filesystem::file_size(ply), 100u);
}

void expect_one_line_exit_2(const test_support::CommandResult& r, const std::string& mention) {
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find(mention), std::string::npos) << r.err;
}

TEST_F(PlanCommand, BadArgumentsExitTwoWithOneLine) {
  const std::string out = " -o " + (dir_.path() / "x.mpf").string();
  expect_one_line_exit_2(run_command(plan(out + " --radius 0 --scallop 0.1")), "--radius");
  expect_one_line_exit_2(run_command(plan(out + " --radius -3 --scallop 0.1")), "--radius");
  expect_one_line_exit_2(run_command(plan(out + " --radius 4 --scallop 0")), "--scallop");
  expect_one_line_exit_2(run_command(plan(out + " --radius 4 --scallop 4")), "--scallop");
  expect_one_line_exit_2(run_command(plan(out + " --radius 4 --scallop 0.1 --strategy zigzag")), "--strategy");
  expect_one_line_exit_2(run_command(plan(out + " --radius 4 --scallop 0.1 --mode fast")), "fast");
  expect_one_line_exit_2(run_command(plan(out + " --radius 4 --scallop 0.1 --curvature gauss")), "gauss");
  expect_one_line_exit_2(run_command(plan(out + " --radius 4 --scallop 0.1 --safe-z -30")), "--safe-z");
  expect_one_line_exit_2(run_command(plan(out + " --radius 4 --scallop 0.1 --feed 99999")), "--feed");
  expect_one_line_exit_2(run_command(plan("--radius 4 --scallop 0.1")), "-o");
  expect_one_line_exit_2(
      run_command(spiraldnc_binary() + " plan /nonexistent/mesh.stl" + out + " --radius 4 --scallop 0.1"), "mesh.stl");
  EXPECT_FALSE(std::filesystem::exists(dir_.path() / "x.mpf"));
}

// The bundled sample has a hollow at the foot of its boss narrower than the 4 mm ball: the contour strategy
// judges coverage by contact distance, which does not hold where the contact jumps, so it refuses the part.
TEST_F(PlanCommand, ContourStrategyRefusesASurfaceTheBallCannotFollow) {
  const std::string sample = std::string(SPIRALDNC_SOURCE_DIR) + "/data/sample-part.stl";
  const auto program = dir_.path() / "s.mpf";
  const auto r = run_command(spiraldnc_binary() + " -q plan " + sample + " -o " + program.string() +
                             " --radius 4 --scallop 0.05 --strategy contour");
  expect_one_line_exit_2(r, "use --strategy spiral");
  EXPECT_FALSE(std::filesystem::exists(program));
}

TEST_F(PlanCommand, VertexLimitOfTheProfileIsAnInputError) {
  std::string profile = slurp(std::filesystem::path(SPIRALDNC_SOURCE_DIR) / "config/machines/siemens-802d.toml");
  const auto at = profile.find("vertex_limit = ");
  ASSERT_NE(at, std::string::npos);
  profile.replace(at, profile.find('\n', at) - at, "vertex_limit = 100");
  const auto path = dir_.write("tiny.toml", profile);
  const auto r = run_command(
      plan("-o " + (dir_.path() / "x.mpf").string() + " --radius 4 --scallop 0.05 --profile " + path.string()));
  expect_one_line_exit_2(r, "100");
}

// The bundled sample's bumps have saddle-shaped flanks (one direction convex, the other concave) where Eq. 1's
// mean radius is concave or near flat: the interval it gives leaves 0.062 mm of a 0.05 mm scallop across the
// vertex spiral's rows that run along the concave direction. Judged by the most convex direction, the cut
// stays within h (up to 5 %: the normal-distance measure is the vertical error times the cosine of the slope
// of one triangle). The vertex spiral's rows stand where the interval puts the mesh's vertices, so it shows
// the measure bare; the default spiral measures its coverage from the swept balls.
TEST(PlanAccuracy, SampleFlanksStayWithinTheScallopWhenJudgedByTheConvexDirection) {
  test_support::TempDir dir;
  const std::string sample = std::string(SPIRALDNC_SOURCE_DIR) + "/data/sample-part.stl";
  auto max_undercut_normal_mm = [&](const std::string& curvature) {
    const auto program = dir.path() / (curvature + ".mpf"), report = dir.path() / (curvature + ".json");
    const auto p = run_command(spiraldnc_binary() + " -q plan " + sample + " -o " + program.string() +
                               " --radius 4 --scallop 0.05 --strategy vertex-spiral --curvature " + curvature);
    EXPECT_EQ(p.exit_code, 0) << p.err;
    const auto v = run_command(spiraldnc_binary() + " -q verify " + sample + " " + program.string() +
                               " --radius 4 --scallop 0.05 --grid 0.04 --report " + report.string());
    EXPECT_EQ(v.exit_code, 0) << v.err;
    const auto j = nlohmann::json::parse(slurp(report));
    EXPECT_LE(j["max_overcut_mm"].get<double>(), 0.002 + 0.001) << curvature;
    return j["max_undercut_normal_mm"].get<double>();
  };
  EXPECT_LE(max_undercut_normal_mm("principal"), 0.05 * 1.05);
  EXPECT_GT(max_undercut_normal_mm("mean"), 0.05 * 1.1) << "the sample no longer shows what the mean misses";
}

}  // namespace
