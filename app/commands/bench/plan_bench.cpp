// `spiraldnc bench plan`: a generated surface (1 million triangles by default) planned end to end, from
// loading the STL to the written program; one JSON line with the stage times, memory peak and the efficiency
// figure feed length / (area / L) (target <= 1.3 on low-curvature meshes).
#include <chrono>
#include <initializer_list>
#include <filesystem>
#include <iostream>
#include <optional>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include "app/commands/bench/bench_table.h"
#include "app/threads_option.h"
#include "common/atomic_file.h"
#include "common/error.h"
#include "common/machine_profile.h"
#include "common/profile_locator.h"
#include "common/thread_limit.h"
#include "common/tool_profile.h"
#include "engine/mesh/height_field_mesh.h"
#include "engine/mesh/mesh_loader.h"
#include "engine/mesh/mesh_writer.h"
#include "engine/plan/plan_pipeline.h"
#include "engine/plan/plan_post.h"
#include "engine/plan/plan_summary.h"

namespace app {
namespace {

struct PlanBenchArgs {
  std::string surface = "dome", strategy = "spiral", mode = "exact", curvature = "principal", keep_dir;
  int cells = 707;  // 2 * 707^2 = 999,698 triangles
  double radius_mm = 4, scallop_mm = 0.05;
  bool rings = false, surface_links = false;
  std::optional<double> stock_mm;  // as plan --stock: entries plunge from the approach height above it
};

double since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

int run_plan_bench(const PlanBenchArgs& a) {
  if (a.cells < 2 || a.cells > 3000) throw common::InputError("--cells must be between 2 and 3000");
  const std::filesystem::path dir =
      a.keep_dir.empty() ? std::filesystem::temp_directory_path() / ("spiraldnc-plan-bench-" + std::to_string(getpid()))
                         : std::filesystem::path(a.keep_dir);
  std::filesystem::create_directories(dir);
  const auto stl = dir / (a.surface + ".stl"), program_file = dir / "BENCH.MPF";
  {
    const engine::TriMesh generated = engine::make_named_surface(a.surface, a.cells);
    engine::write_mesh(generated, stl);
  }
  const common::MachineProfile machine = common::default_machine_profile();
  const common::ToolProfile tool =
      common::load_tool_profile(common::locate_profile(common::ProfileKind::Tool, machine.tool));

  const auto t0 = std::chrono::steady_clock::now();
  const engine::LoadedMesh loaded = engine::load_mesh(stl);
  const double load_s = since(t0);
  engine::PlanRequest request;
  request.radius_mm = a.radius_mm;
  request.scallop_mm = a.scallop_mm;
  request.strategy = engine::parse_plan_strategy(a.strategy);
  request.mode = engine::parse_refine_mode(a.mode);
  request.curvature = engine::parse_curvature_measure(a.curvature);
  if (a.rings && (request.strategy != engine::PlanStrategy::vertex_spiral || request.mode != engine::RefineMode::exact))
    throw common::InputError("--rings needs --strategy vertex-spiral and --mode exact");
  request.ring_align = a.rings;
  request.vertex_limit = machine.vertex_limit;
  request.path.safe_z_mm = loaded.report.bbox_max_mm.z + 10;
  if (a.stock_mm) {
    // A stock top too high for the safe height is refused by the path writer's own check, as in plan.
    if (!(*a.stock_mm >= 0)) throw common::InputError("--stock must be >= 0 mm above the part");
    request.path.set_stock(loaded.report.bbox_max_mm.z, *a.stock_mm, machine.approach_clearance_mm);
  }
  request.path.surface_links = a.surface_links;
  request.path.feed_mm_per_min = machine.feed_mm_per_min;
  request.path.plunge_feed_mm_per_min = machine.plunge_feed_mm_per_min;
  request.path.gouge.tolerance_mm = machine.gouge_tolerance_mm;
  request.rapid_mm_per_min = machine.rapid_mm_per_min;
  engine::PlanResult result = engine::run_plan_pipeline(loaded.mesh, request);
  const auto t_write = std::chrono::steady_clock::now();
  engine::PlanPostOptions post;
  post.program_name = "BENCH";
  post.spindle_rpm = machine.spindle_rpm;
  post.safe_z_mm = request.path.safe_z_mm;
  const engine::PostResult posted = engine::post_planned_program(result, machine, tool, post, program_file);
  const double write_s = since(t_write), total_s = since(t0);

  const engine::PlanSummary& s = result.summary;
  const double area_over_l = (s.area_in_mm2 - s.area_left_out_mm2) / s.interval_flat_mm;
  // The path's figures are the plan report's own (which of them a strategy has is decided there), in its order.
  const auto report = nlohmann::ordered_json::parse(engine::plan_summary_json(s));
  nlohmann::ordered_json j;
  const auto from_report = [&](std::initializer_list<const char*> keys) {
    for (const char* key : keys)
      if (report.contains(key)) j[key] = report[key];
  };
  j["bench"] = "plan";
  j["surface"] = a.surface;
  from_report({"strategy", "mode", "curvature"});
  j["triangles_in"] = loaded.report.triangles_in;
  j["radius_mm"] = a.radius_mm;
  j["scallop_mm"] = a.scallop_mm;
  from_report({"interval_flat_mm", "offset_vertices", "cl_points", "rows", "retracts", "corner_escapes",
               "surface_links", "surface_link_mm", "levels", "chains", "coverage_spurs", "coverage_left", "sharp_turns",
               "areas"});
  j["feed_length_mm"] = s.feed_length_mm;
  j["area_over_interval_mm"] = area_over_l;
  j["feed_over_area_per_interval"] = s.feed_length_mm / area_over_l;
  j["stock_mm"] = a.stock_mm ? nlohmann::json(*a.stock_mm) : nlohmann::json(nullptr);
  j["max_step_over_interval"] = s.max_step_over_interval;
  j["moves"] = result.path.moves().size();
  j["program_bytes"] = posted.report.bytes;
  j["program_blocks"] = posted.report.blocks;
  j["threads"] = common::worker_threads();
  j["load_s"] = load_s;
  for (const auto& [name, seconds] : s.stage_seconds) j[name + "_s"] = seconds;
  j["post_s"] = write_s;
  j["seconds"] = total_s;
  j["peak_memory_mb"] = engine::peak_memory_mb();
  if (!s.refine_json.empty()) j["refine"] = nlohmann::ordered_json::parse(s.refine_json);
  std::cout << j.dump() << "\n";
  if (a.keep_dir.empty()) std::filesystem::remove_all(dir);
  return common::kExitOk;
}

}  // namespace

void add_plan_bench(CLI::App& bench, CommandTable& table) {
  auto args = std::make_shared<PlanBenchArgs>();
  CLI::App* c = bench.add_subcommand("plan", "Plan a generated surface from load to program");
  c->add_option("--surface", args->surface, "Generated surface (height_field_mesh.h names: dome, face, ...)");
  c->add_option("--cells", args->cells, "Grid cells per side (triangles = 2 cells^2; 707 -> 1 million)");
  c->add_option("--radius", args->radius_mm, "Ball radius in mm");
  c->add_option("--scallop", args->scallop_mm, "Scallop height in mm");
  c->add_option("--strategy", args->strategy, "spiral, vertex-spiral, parallel or contour");
  c->add_option("--mode", args->mode, "exact or paper");
  c->add_option("--curvature", args->curvature, "principal or mean (plan --curvature)");
  c->add_flag("--rings", args->rings, "Rows on rings from the boundary (plan --rings)");
  c->add_flag("--surface-links", args->surface_links,
              "Corner escapes linked over the cut surface (plan --links surface)");
  c->add_option("--keep", args->keep_dir, "Keep the STL and the program in this folder");
  add_threads_option(*c);
  c->add_option("--stock", args->stock_mm, "Stock top above the part in mm (plan --stock); none: plunge from safe Z");
  table.push_back({c, [args]() { return run_plan_bench(*args); }});
}

}  // namespace app
