// `spiraldnc bench dropcutter`: the grid, the JSON line, the dump, and its usage errors.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>
#include <utility>

#include <nlohmann/json.hpp>

#include "common/atomic_file.h"
#include "engine/geometry/drop_cutter.h"
#include "engine/mesh/height_field_mesh.h"
#include "engine/mesh/mesh_writer.h"
#include "support/temp_dir.h"

namespace {

using test_support::run_command;
using test_support::spiraldnc_binary;

std::map<std::pair<double, double>, double> read_dump(const std::filesystem::path& path) {
  std::map<std::pair<double, double>, double> tips;
  std::istringstream lines(common::read_file(path));
  double x, y, z;
  while (lines >> x >> y >> z) tips[{x, y}] = z;
  return tips;
}

TEST(DropcutterBench, PrintsOneJsonLineAndDumpsExactTips) {
  test_support::TempDir dir;
  const engine::TriMesh mesh = engine::make_named_surface("two-areas", 20);
  write_mesh(mesh, dir.path() / "two.stl");
  const std::string base =
      spiraldnc_binary() + " -q bench dropcutter " + (dir.path() / "two.stl").string() + " --radius 3 --grid 5";
  const auto r = run_command(base + " --threads 3 --dump " + (dir.path() / "tips.txt").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
  const auto figures = nlohmann::json::parse(r.out);
  EXPECT_EQ(figures["points"], 21 * 21);  // -50..50 in steps of 5 on both axes
  EXPECT_GT(figures["points_per_s"].get<double>(), 0);
  EXPECT_GT(figures["seconds"].get<double>(), 0);

  // The gap |x| < 10 minus the reach of the ball (3 mm) holds columns x = -5, 0, 5 without contact.
  const auto tips = read_dump(dir.path() / "tips.txt");
  EXPECT_EQ(figures["hits"], tips.size());
  EXPECT_EQ(tips.size(), static_cast<std::size_t>(18 * 21));
  const engine::DropCutter cutter(mesh, 3);
  for (const auto& [xy, z] : tips) {
    const engine::DropResult expected = cutter.drop(xy.first, xy.second);
    ASSERT_TRUE(expected.hit) << xy.first << ", " << xy.second;
    EXPECT_NEAR(z, expected.tip_z_mm, 1e-4) << xy.first << ", " << xy.second;  // stl floats + 6 decimals
  }

  // One thread gives the same tips.
  ASSERT_EQ(run_command(base + " --threads 1 --dump " + (dir.path() / "one.txt").string()).exit_code, 0);
  EXPECT_EQ(common::read_file(dir.path() / "one.txt"), common::read_file(dir.path() / "tips.txt"));
}

TEST(DropcutterBench, UsageAndInputErrorsExitTwoOnOneLine) {
  test_support::TempDir dir;
  write_mesh(engine::make_named_surface("dome", 4), dir.path() / "dome.stl");
  const std::string mesh = (dir.path() / "dome.stl").string();
  for (const std::string& args :
       {mesh + " --radius 0 --grid 1", mesh + " --radius 3 --grid -1", mesh + " --radius 3 --grid 1 --threads 0",
        mesh + " --grid 1", (dir.path() / "none.stl").string() + " --radius 3 --grid 1"}) {
    const auto r = run_command(spiraldnc_binary() + " bench dropcutter " + args);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << args;
  }
}

}  // namespace
