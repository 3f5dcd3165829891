// `spiraldnc verify`: the executable on real files (an STL written by the mesh module, a program posted by
// the G-code module, a simulator-style trace), its JSON report, its PNG and its input errors.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "engine/gcode/post_program.h"
#include "engine/mesh/height_field_mesh.h"
#include "engine/mesh/mesh_writer.h"
#include "engine/verify/error_map_png.h"
#include "engine/verify/rgb_image.h"
#include "support/temp_dir.h"

namespace {

using test_support::run_command;
using test_support::spiraldnc_binary;

// A 40 x 40 mm plane at z = 0 and a program of parallel passes at `spacing_mm` touching it (tip at z = 0).
struct PlaneJob {
  test_support::TempDir dir;
  std::filesystem::path mesh, program;
  PlaneJob(double spacing_mm, double pass_z_mm = 0, bool rapid_crash = false) {
    engine::GridSpec spec;
    spec.x_min_mm = spec.y_min_mm = -20;
    spec.x_max_mm = spec.y_max_mm = 20;
    spec.cells_x = spec.cells_y = 4;
    mesh = dir.path() / "plane.stl";
    engine::write_mesh(engine::make_height_field_mesh([](double, double) { return 0.0; }, spec), mesh);
    engine::ToolPath path({-20, -20, 10});
    path.move(engine::rapid_to({-20, -20, 2}));
    const int rows = static_cast<int>(std::floor(40 / spacing_mm + 1e-9)) + 1;
    for (int k = 0; k < rows; ++k) {
      const double y = -20 + k * spacing_mm, x0 = k % 2 == 0 ? -20 : 20;
      path.move(engine::feed_to({x0, y, pass_z_mm}, 1000));
      path.move(engine::feed_to({-x0, y, pass_z_mm}, 1000));
    }
    path.move(engine::rapid_to({20, 20, 10}));
    if (rapid_crash) {
      path.move(engine::rapid_to({0, 0, 10}));
      path.move(engine::rapid_to({0, 0, -0.5}));  // G0 into the part
      path.move(engine::rapid_to({0, 10, -0.5}));
      path.move(engine::rapid_to({0, 10, 10}));
    }
    program = dir.write("plane.mpf", engine::post_to_string(path, engine::PostSettings{}, engine::MergeOptions{}));
  }
  std::string command(const std::string& extra) const {
    return spiraldnc_binary() + " verify " + mesh.string() + " " + program.string() + " " + extra;
  }
};

nlohmann::json read_json(const std::filesystem::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

TEST(VerifyCommand, ParallelPassesOnAPlaneReportTheirScallopAndConsistentFields) {
  const PlaneJob job(1.2);
  const auto report = job.dir.path() / "verify.json";
  const auto r =
      run_command(job.command("--radius 4 --scallop 0.05 --allowance 0.03 --grid 0.02 --report " + report.string()));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = read_json(report);
  for (const char* key :
       {"max_undercut_mm", "p99_undercut_mm", "mean_undercut_mm", "max_overcut_mm", "within_allowance_pct",
        "coverage_pct", "feed_length_mm", "rapid_length_mm", "retracts", "grid_mm", "seconds"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  const double h = 4 - std::sqrt(16 - 0.36);  // scallop of 1.2 mm passes: 0.0454 mm
  const double grid_error = 0.01 * 0.6 / std::sqrt(16 - 0.36);
  EXPECT_NEAR(j["max_undercut_mm"].get<double>(), h, grid_error + 1e-6);
  EXPECT_LE(j["max_overcut_mm"].get<double>(), 0.0005);  // program words are rounded to 0.001 mm
  EXPECT_LE(j["p99_undercut_mm"].get<double>(), j["max_undercut_mm"].get<double>());
  EXPECT_LT(j["mean_undercut_mm"].get<double>(), j["p99_undercut_mm"].get<double>());
  EXPECT_GT(j["within_allowance_pct"].get<double>(), 50);
  EXPECT_LT(j["within_allowance_pct"].get<double>(), 100);  // cusps above 0.03 mm exist
  EXPECT_NEAR(j["within_allowance_pct"].get<double>() + j["undercut_pct"].get<double>() + j["gouge_pct"].get<double>(),
              100, 1e-9);
  EXPECT_EQ(j["coverage_pct"].get<double>(), 100);
  EXPECT_NEAR(j["feed_length_mm"].get<double>(), 2 + 34 * 40 + 33 * 1.2, 0.01);
  EXPECT_EQ(j["retracts"].get<int>(), 1);
  EXPECT_EQ(j["grid_mm"].get<double>(), 0.02);
  EXPECT_EQ(j["rapid_cut_cells"].get<int>(), 0);
  EXPECT_EQ(j["source"], "gcode");
  // The worst cell is on a cusp: midway between two passes 1.2 mm apart, within a cell.
  ASSERT_TRUE(j["max_undercut_normal_at_mm"].is_array()) << j.dump();
  const double worst_y_mm = j["max_undercut_normal_at_mm"][1].get<double>();
  EXPECT_NEAR(std::fmod(worst_y_mm + 20, 1.2), 0.6, 0.02 + 1e-9) << worst_y_mm;
}

TEST(VerifyCommand, APngOfTheLayoutSizeIsWrittenAndDecodes) {
  const PlaneJob job(1.2);
  const auto png = job.dir.path() / "errormap.png";
  const auto r = run_command(job.command("--radius 4 --allowance 0.03 --grid 0.1 --png " + png.string()));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const engine::RgbImage image = engine::read_png(png);
  const engine::ErrorMapLayout layout = engine::error_map_layout(engine::ZMapGrid::covering(-20, 20, -20, 20, 0.1));
  EXPECT_EQ(image.width(), layout.width_px);
  EXPECT_EQ(image.height(), layout.height_px);
  const nlohmann::json j = nlohmann::json::parse(r.out);  // no --report: the report goes to stdout
  EXPECT_TRUE(j.contains("max_undercut_mm"));
}

TEST(VerifyCommand, ARapidThroughThePartIsReportedAsGouge) {
  const PlaneJob job(1.2, 0, true);
  const auto png = job.dir.path() / "crash.png";
  const auto r = run_command(job.command("--radius 4 --allowance 0.05 --grid 0.1 --png " + png.string()));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  const engine::RgbImage image = engine::read_png(png);
  int magenta = 0, red = 0;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      magenta += image.at(x, y) == engine::kRapidCutColour ? 1 : 0;
      red += image.at(x, y).r > 100 && image.at(x, y).g < 40 && image.at(x, y).b < 40 ? 1 : 0;
    }
  }
  EXPECT_GT(magenta, 500);  // the crash is drawn (the legend swatch alone is 18 x 18 = 324)
  EXPECT_NEAR(j["max_overcut_mm"].get<double>(), 0.5, 0.001);
  // The deepest cell is under the tip of the rapid along X0 from Y0 to Y10.
  ASSERT_TRUE(j["max_overcut_at_mm"].is_array()) << j.dump();
  EXPECT_LE(std::abs(j["max_overcut_at_mm"][0].get<double>()), 0.1);
  EXPECT_GE(j["max_overcut_at_mm"][1].get<double>(), -0.1);
  EXPECT_LE(j["max_overcut_at_mm"][1].get<double>(), 10.1);
  EXPECT_GT(j["rapid_cut_cells"].get<int>(), 100);
  EXPECT_GT(j["gouge_pct"].get<double>(), 0);
  EXPECT_NE(r.err.find("rapid"), std::string::npos) << r.err;
}

TEST(VerifyCommand, ASimulatorTraceIsVerifiedAsExecuted) {
  const PlaneJob job(1.2);
  // The passes of the plane job as a trace: a first row (the start), the approach, then the feed moves.
  std::ostringstream csv;
  csv << "block,x,y,z,feed_mm_min\n1,-20.0000,-20.0000,10.0000,0.0\n2,-20.0000,-20.0000,0.5000,300.0\n";
  csv << "3,20.0000,-20.0000,0.5000,1000.0\n4,20.0000,-20.0000,10.0000,0.0\n";
  const auto trace = job.dir.write("trace.csv", csv.str());
  const auto r = run_command(spiraldnc_binary() + " verify " + job.mesh.string() + " " + trace.string() +
                             " --radius 4 --allowance 0.6 --grid 0.1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["source"], "simulator-trace");
  EXPECT_NEAR(j["feed_length_mm"].get<double>(), 9.5 + 40, 1e-6);
  EXPECT_LT(j["coverage_pct"].get<double>(), 30);  // one pass of a 8 mm ball over a 40 mm plate
  EXPECT_EQ(j["retracts"].get<int>(), 1);
}

TEST(VerifyCommand, BadInputsExitTwoWithTheReason) {
  const PlaneJob job(1.2);
  const auto missing_mesh = run_command(spiraldnc_binary() + " verify /nonexistent.stl " + job.program.string() +
                                        " --radius 4 --allowance 0.05");
  EXPECT_EQ(missing_mesh.exit_code, 2);
  EXPECT_NE(missing_mesh.err.find("nonexistent.stl"), std::string::npos) << missing_mesh.err;

  const auto bad = job.dir.write("bad.mpf", "%_N_BAD_MPF\n;$PATH=/_N_MPF_DIR\nN10 G0 Z10\nN20 G1 X1 Q5 F100\n");
  const auto unparseable = run_command(spiraldnc_binary() + " verify " + job.mesh.string() + " " + bad.string() +
                                       " --radius 4 --allowance 0.05");
  EXPECT_EQ(unparseable.exit_code, 2);
  EXPECT_NE(unparseable.err.find("bad.mpf:4"), std::string::npos) << unparseable.err;

  const auto bad_trace = job.dir.write("bad.csv", "block,x,y,z,feed_mm_min\n1,0,0,oops,0\n");
  const auto trace = run_command(spiraldnc_binary() + " verify " + job.mesh.string() + " " + bad_trace.string() +
                                 " --radius 4 --allowance 0.05");
  EXPECT_EQ(trace.exit_code, 2);
  EXPECT_NE(trace.err.find("bad.csv:2"), std::string::npos) << trace.err;

  for (const std::string flags :
       {"--allowance 0.05", "--radius 4", "--radius -1 --allowance 0.05", "--radius 4 --allowance 0.05 --grid -0.1",
        "--radius 4 --allowance 0.05 --cutter cone"}) {
    const auto r = run_command(job.command(flags));
    EXPECT_EQ(r.exit_code, 2) << flags << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << flags << ": " << r.err;
  }
  const auto no_program =
      run_command(spiraldnc_binary() + " verify " + job.mesh.string() + " /nope.mpf --radius 4 --allowance 0.05");
  EXPECT_EQ(no_program.exit_code, 2);
}

}  // namespace
