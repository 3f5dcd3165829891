// `spiraldnc bench dropcutter MESH --radius R --grid G [--threads N] [--dump FILE]`: drops the ball on the
// regular XY grid x = xmin + i*G (up to xmax), y likewise, over the mesh's bounding box and prints one JSON
// line {points, hits, seconds, points_per_s, cpu_seconds, points_per_cpu_s, ...}; --dump writes "x y z" (tool tip) for
// each hit.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "app/commands/bench/bench_report.h"
#include "app/commands/bench/bench_table.h"
#include "app/threads_option.h"
#include "common/atomic_file.h"
#include "common/error.h"
#include "common/thread_limit.h"
#include "engine/geometry/drop_cutter.h"
#include "engine/mesh/mesh_loader.h"

namespace app {
namespace {

struct DropcutterOptions {
  std::string mesh_path;
  double radius_mm = 0;
  double grid_mm = 0;
  std::string dump_path;
};

// Grid positions min + i * step for i = 0.. while within max (a hair of slack for rounding).
std::vector<double> axis(double min_mm, double max_mm, double step_mm) {
  std::vector<double> values;
  const double count = std::floor((max_mm - min_mm) / step_mm + 1e-9);
  for (std::int64_t i = 0; i <= static_cast<std::int64_t>(count); ++i) values.push_back(min_mm + i * step_mm);
  return values;
}

int run_dropcutter(const DropcutterOptions& options) {
  if (!(options.radius_mm > 0) || !std::isfinite(options.radius_mm))
    throw common::InputError("--radius must be a positive number of mm");
  if (!(options.grid_mm > 0) || !std::isfinite(options.grid_mm))
    throw common::InputError("--grid must be a positive number of mm");

  const engine::LoadedMesh loaded = engine::load_mesh(options.mesh_path);
  const BenchClock index_clock;
  const engine::DropCutter cutter(loaded.mesh, options.radius_mm);
  const double index_seconds = index_clock.wall_s();

  const engine::Vec3 lo = cutter.bounds_min_mm(), hi = cutter.bounds_max_mm();
  if ((hi.x - lo.x) / options.grid_mm > 1e5 || (hi.y - lo.y) / options.grid_mm > 1e5)
    throw common::InputError("--grid " + std::to_string(options.grid_mm) + " mm gives more than 1e5 points per row");
  const std::vector<double> xs = axis(lo.x, hi.x, options.grid_mm), ys = axis(lo.y, hi.y, options.grid_mm);
  const std::size_t points = xs.size() * ys.size();

  const BenchClock drop_clock;
  const engine::LargeBuffer<engine::DropResult> results = engine::drop_grid(cutter, xs, ys);
  const double seconds = drop_clock.wall_s(), cpu_seconds = drop_clock.cpu_s();

  std::size_t hits = 0;
  for (const engine::DropResult& r : results) hits += r.hit ? 1 : 0;
  if (!options.dump_path.empty()) {
    common::AtomicFileWriter dump(options.dump_path);
    char line[96];
    for (std::size_t j = 0; j < ys.size(); ++j)
      for (std::size_t i = 0; i < xs.size(); ++i) {
        const engine::DropResult& r = results[j * xs.size() + i];
        if (!r.hit) continue;
        const int n = std::snprintf(line, sizeof line, "%.6f %.6f %.6f\n", xs[i], ys[j], r.tip_z_mm);
        dump.write(std::string_view(line, static_cast<std::size_t>(n)));
      }
    dump.commit();
  }

  const nlohmann::json figures = {{"bench", "dropcutter"},
                                  {"mesh", options.mesh_path},
                                  {"triangles", cutter.triangle_count()},
                                  {"radius_mm", options.radius_mm},
                                  {"grid_mm", options.grid_mm},
                                  {"threads", common::worker_threads()},
                                  {"points", points},
                                  {"hits", hits},
                                  {"index_seconds", index_seconds},
                                  {"seconds", seconds},
                                  {"points_per_s", per_second(static_cast<double>(points), seconds)},
                                  {"cpu_seconds", cpu_seconds},
                                  {"points_per_cpu_s", per_second(static_cast<double>(points), cpu_seconds)}};
  print_bench_line(figures);
  return common::kExitOk;
}

}  // namespace

void add_dropcutter_bench(CLI::App& bench, CommandTable& table) {
  register_bench<DropcutterOptions>(
      bench, table, "dropcutter", "Drop a ball cutter on a grid over a mesh",
      [](CLI::App& c, DropcutterOptions& o) {
        c.add_option("mesh", o.mesh_path, "Mesh file (.stl .obj .ply .off), mm")->required();
        c.add_option("--radius", o.radius_mm, "Ball radius, mm")->required();
        c.add_option("--grid", o.grid_mm, "Grid step in X and Y, mm")->required();
        add_threads_option(c);
        c.add_option("--dump", o.dump_path, "Write 'x y z' (tool tip, mm) for each point that touches the mesh");
      },
      run_dropcutter);
}

}  // namespace app
