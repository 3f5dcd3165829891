// `spiraldnc bench refine`: curvature + offset + coarsening + local subdivision on a surface of about
// --triangles triangles that the benchmark generates itself (a dome of radius 0.8 * span, as the test
// surfaces), printing the stage statistics as one JSON line. Default paper mode; --mode exact builds the
// drop-cutter first (its build time is reported apart as dropcutter_build_s) and drops every CL point.
#include <cmath>
#include <memory>

#include "app/commands/bench/bench_report.h"
#include "app/commands/bench/bench_table.h"
#include "app/threads_option.h"
#include "common/error.h"
#include "engine/geometry/drop_cutter.h"
#include "engine/mesh/height_field_mesh.h"
#include "engine/offset/refine_offset.h"

namespace app {

namespace {

struct RefineBenchOptions {
  std::size_t triangles = 1000000;
  double span_mm = 100;
  double radius_mm = 4;
  double scallop_mm = 0.01;
  std::string model = "eq2";
  std::string mode = "paper";
  bool no_coarsen = false;
  std::size_t vertex_limit = 20000000;
};

int run_refine_bench(const RefineBenchOptions& options) {
  if (options.triangles < 2) throw common::InputError("--triangles must be at least 2");
  if (!(options.span_mm > 0) || !std::isfinite(options.span_mm)) {
    throw common::InputError("--span must be a positive number of mm");
  }
  const int cells = static_cast<int>(std::lround(std::sqrt(static_cast<double>(options.triangles) / 2)));
  engine::GridSpec grid;
  grid.x_min_mm = grid.y_min_mm = -options.span_mm / 2;
  grid.x_max_mm = grid.y_max_mm = options.span_mm / 2;
  grid.cells_x = grid.cells_y = std::max(cells, 1);
  const double sphere_mm = 0.8 * options.span_mm;
  const engine::TriMesh design = engine::make_height_field_mesh(
      [sphere_mm](double x, double y) {
        return std::sqrt(std::max(sphere_mm * sphere_mm - x * x - y * y, 0.0)) - sphere_mm;
      },
      grid);

  engine::RefineOptions refine;
  refine.radius_mm = options.radius_mm;
  refine.scallop_mm = options.scallop_mm;
  refine.model = engine::parse_interval_model(options.model);
  refine.mode = engine::parse_refine_mode(options.mode);
  refine.coarsen = !options.no_coarsen;
  refine.vertex_limit = options.vertex_limit;
  std::unique_ptr<engine::DropCutter> drop_cutter;
  const BenchClock build_timer;
  if (refine.mode == engine::RefineMode::exact)
    drop_cutter = std::make_unique<engine::DropCutter>(design, refine.radius_mm);
  const double dropcutter_build_cpu_s = build_timer.cpu_s();
  const BenchClock stage_timer;
  const engine::RefinedOffset refined = engine::refine_offset_mesh(design, refine, drop_cutter.get());
  const double stage_cpu_s = stage_timer.cpu_s();
  // The stage's own figures, then the bench's parameters.
  nlohmann::ordered_json figures = nlohmann::ordered_json::parse(engine::refine_stats_json(refined.stats));
  figures["stage_cpu_s"] = stage_cpu_s;
  figures["dropcutter_build_cpu_s"] = dropcutter_build_cpu_s;
  figures["mode"] = options.mode;
  figures["bench"] = "refine";
  figures["span_mm"] = options.span_mm;
  figures["radius_mm"] = options.radius_mm;
  figures["scallop_mm"] = options.scallop_mm;
  figures["model"] = options.model;
  figures["coarsen"] = refine.coarsen;
  print_bench_line(figures);
  return common::kExitOk;
}

}  // namespace

void add_refine_bench(CLI::App& bench, CommandTable& table) {
  register_bench<RefineBenchOptions>(
      bench, table, "refine", "Curvature, offset and local subdivision of a generated surface",
      [](CLI::App& c, RefineBenchOptions& o) {
        c.add_option("--triangles", o.triangles, "Triangles of the generated dome (default 1000000)");
        c.add_option("--span", o.span_mm, "Width of the dome's square footprint, mm (default 100)");
        c.add_option("--radius", o.radius_mm, "Ball radius r, mm (default 4)");
        c.add_option("--scallop", o.scallop_mm, "Scallop height h, mm (default 0.01)");
        c.add_option("--model", o.model, "Interval model eq2 | eq3 | eq4 (default eq2)");
        c.add_option("--mode", o.mode, "paper | exact (default paper)");
        add_threads_option(c);
        c.add_flag("--no-coarsen", o.no_coarsen, "Skip the coarsening of edges far below the interval");
        c.add_option("--vertex-limit", o.vertex_limit, "Offset vertex limit (default 20000000)");
      },
      run_refine_bench);
}

}  // namespace app
