// The bad-input matrix of docs/robustness.md, at the command line: each bad input exits 2 (usage or input)
// with one line on stderr naming what was wrong, and leaves no half-written output behind. Rows covered by the
// stages' own suites are listed in docs/robustness.md with their tests.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>

#include "support/temp_dir.h"

namespace {

using test_support::run_command;
using test_support::spiraldnc_binary;
using test_support::TempDir;

void expect_one_line_exit_2(const test_support::CommandResult& r, const std::string& names) {
  EXPECT_EQ(r.exit_code, 2) << r.err;
  const std::string last =
      r.err.substr(r.err.rfind("spiraldnc: ") == std::string::npos ? 0 : r.err.rfind("spiraldnc: "));
  EXPECT_EQ(std::count(last.begin(), last.end(), '\n'), 1) << r.err;
  EXPECT_NE(last.find(names), std::string::npos) << "expected '" << names << "' in: " << r.err;
}

std::string sample() { return std::string(SPIRALDNC_SOURCE_DIR) + "/data/sample-part.stl"; }

TEST(Robustness, BinaryGarbageMeshIsRejected) {
  TempDir dir;
  std::mt19937 rng(7);
  std::string bytes(4096, '\0');
  for (auto& c : bytes) c = static_cast<char>(rng());
  const auto mesh = dir.write("garbage.stl", bytes);
  const auto program = dir.path() / "out.mpf";
  expect_one_line_exit_2(
      run_command(spiraldnc_binary() + " -q plan " + mesh.string() + " -o " + program.string() + " --scallop 0.05"),
      "garbage.stl");
  EXPECT_FALSE(std::filesystem::exists(program)) << "no program may be written for a bad mesh";
}

// A real 10,000,000-triangle binary STL (84 + 50 * 10^7 bytes, sparse: no disk used) is beyond the shipped
// machine profile's vertex_limit of 5,000,000: refused from its header, quickly, without reading it.
TEST(Robustness, TenMillionTriangleMeshIsRejectedByTheVertexLimit) {
  TempDir dir;
  const auto mesh = dir.path() / "ten-million.stl";
  {
    std::string header(84, '\0');
    const std::uint32_t count = 10'000'000;
    std::memcpy(header.data() + 80, &count, sizeof count);
    std::ofstream out(mesh, std::ios::binary);
    out.write(header.data(), static_cast<std::streamsize>(header.size()));
  }
  std::filesystem::resize_file(mesh, 84 + 50ull * 10'000'000);
  const auto program = dir.path() / "out.mpf";
  const auto r = run_command(spiraldnc_binary() + " -q plan " + mesh.string() + " -o " + program.string() +
                             " --radius 4 --scallop 0.05");
  expect_one_line_exit_2(r, "vertex_limit");  // read whole, its zero triangles would say "empty mesh" instead
  EXPECT_NE(r.err.find("ten-million.stl"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(program));
}

TEST(Robustness, HugeCoordinatesAreRejectedAgainstTheMachineTravel) {
  TempDir dir;
  const auto mesh = dir.write("huge.stl",
                              "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 3e30 0 0\n"
                              "vertex 0 3e30 0\nendloop\nendfacet\nendsolid s\n");
  expect_one_line_exit_2(run_command(spiraldnc_binary() + " -q plan " + mesh.string() + " -o " +
                                     (dir.path() / "o.mpf").string() + " --scallop 0.05"),
                         "more than the machine's");
}

TEST(Robustness, AbsurdRadiusAndScallopAreRejected) {
  TempDir dir;
  const std::string plan = spiraldnc_binary() + " -q plan " + sample() + " -o " + (dir.path() / "o.mpf").string();
  expect_one_line_exit_2(run_command(plan + " --scallop 0.05 --radius 1e6"), "--radius");
  expect_one_line_exit_2(run_command(plan + " --scallop 0.05 --radius 0"), "--radius");
  expect_one_line_exit_2(run_command(plan + " --scallop 0.05 --radius -3"), "--radius");
  expect_one_line_exit_2(run_command(plan + " --scallop 0"), "--scallop");
  expect_one_line_exit_2(run_command(plan + " --scallop 9 --radius 4"), "--scallop");
}

TEST(Robustness, ProgramWithoutM30IsRejectedByTheCheck) {
  TempDir dir;
  const auto program =
      dir.write("nom30.mpf", "%_N_NOM30_MPF\n;$PATH=/_N_MPF_DIR\nG90 G17 G71 G94\nG0 Z10\nG1 X1 F100\n");
  expect_one_line_exit_2(run_command(spiraldnc_binary() + " post --check " + program.string()), "without M30");
}

TEST(Robustness, PortThatDoesNotExistIsRejected) {
  TempDir dir;
  const auto program = dir.write("p.mpf", "%_N_P_MPF\n;$PATH=/_N_MPF_DIR\nG0 Z10\nM30\n");
  expect_one_line_exit_2(run_command(spiraldnc_binary() + " -q stream " + program.string() +
                                     " --port /dev/no-such-port --journal " + (dir.path() / "j").string()),
                         "/dev/no-such-port");
}

TEST(Robustness, ProfileWithUnknownKeyIsRejectedByEveryPlanningCommand) {
  TempDir dir;
  const auto profile = dir.write("bad.toml", "name = \"x\"\nspindle_power_kw = 3\n");
  expect_one_line_exit_2(run_command(spiraldnc_binary() + " -q plan " + sample() + " -o " +
                                     (dir.path() / "o.mpf").string() + " --scallop 0.05 --tool " + profile.string()),
                         "bad.toml");
  expect_one_line_exit_2(run_command(spiraldnc_binary() + " -q dryrun --tool " + profile.string() + " --out " +
                                     (dir.path() / "out").string()),
                         "bad.toml");
}

}  // namespace
