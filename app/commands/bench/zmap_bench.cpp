// `spiraldnc bench zmap`: the Z-map cut rate. A generated zig-zag finishing program (tips on the dome
// z = sqrt(80^2 - x^2 - y^2) - 80, the dome of make_named_surface) of --moves short moves over a 100 x 100 mm
// part is cut into a --cells x --cells grid with a ball of --radius on --threads threads; one JSON line.
// Target: 1000 x 1000 cells, 1,000,000 moves, under 10 s on 2 cores.
#include <cmath>

#include "app/commands/bench/bench_report.h"
#include "app/commands/bench/bench_table.h"
#include "app/threads_option.h"
#include "common/error.h"
#include "common/thread_limit.h"
#include "engine/verify/zmap_cutter.h"

namespace app {
namespace {

struct ZMapBenchOptions {
  long moves = 1'000'000;
  int cells = 1000;
  double radius_mm = 4;
  int rows = 200;
};

double dome_mm(double x, double y) { return std::sqrt(80.0 * 80.0 - x * x - y * y) - 80.0; }

int run_zmap_bench(const ZMapBenchOptions& o) {
  if (o.moves < o.rows || o.rows < 2 || o.cells < 1) {
    throw common::InputError("bench zmap: need --moves >= --rows >= 2, --cells >= 1");
  }
  const double half = 50;
  engine::ZMap map(engine::ZMapGrid::covering(-half, half, -half, half, 2 * half / o.cells), 5.0);
  const engine::BallCutter ball(o.radius_mm);
  const long per_row = o.moves / o.rows;
  const double step = 2 * half / per_row, spacing = 2 * half / (o.rows - 1);
  const BenchClock timer;
  engine::ZMapCutter cutter(map, ball);
  cutter.begin({-half, -half, 20});
  cutter.move(engine::rapid_to({-half, -half, dome_mm(-half, -half) + 1}));
  for (int row = 0; row < o.rows; ++row) {
    const double y = -half + row * spacing;
    for (long k = 0; k < per_row; ++k) {
      const double x = row % 2 == 0 ? -half + (k + 1) * step : half - (k + 1) * step;
      cutter.move(engine::feed_to({x, y, dome_mm(x, y)}, 2000));
    }
  }
  cutter.end();
  // CPU time of all threads: the figure that does not depend on what else shares the cores.
  const double seconds = timer.wall_s(), cpu_seconds = timer.cpu_s();
  std::size_t reached = 0;
  for (int j = 0; j < map.grid().cells_y; ++j) {
    for (int i = 0; i < map.grid().cells_x; ++i) reached += map.reached(i, j) ? 1 : 0;
  }
  const nlohmann::json figures = {{"bench", "zmap"},
                                  {"moves", cutter.totals().moves},
                                  {"cells", map.grid().cell_count()},
                                  {"grid_mm", map.grid().cell_mm},
                                  {"radius_mm", o.radius_mm},
                                  {"threads", common::worker_threads()},
                                  {"feed_length_mm", cutter.totals().feed_length_mm},
                                  {"reached_pct", 100.0 * reached / map.grid().cell_count()},
                                  {"seconds", seconds},
                                  {"cpu_seconds", cpu_seconds},
                                  {"moves_per_s", per_second(static_cast<double>(cutter.totals().moves), seconds)}};
  print_bench_line(figures);
  return common::kExitOk;
}

}  // namespace

void add_zmap_bench(CLI::App& bench, CommandTable& table) {
  register_bench<ZMapBenchOptions>(
      bench, table, "zmap", "Cut a generated program into a Z-map",
      [](CLI::App& c, ZMapBenchOptions& o) {
        c.add_option("--moves", o.moves, "Number of feed moves in the program")->capture_default_str();
        c.add_option("--cells", o.cells, "Grid cells per side of the 100 mm part")->capture_default_str();
        c.add_option("--radius", o.radius_mm, "Ball radius in mm")->capture_default_str();
        add_threads_option(c);
        c.add_option("--rows", o.rows, "Zig-zag rows of the program")->capture_default_str();
      },
      run_zmap_bench);
}

}  // namespace app
