// `spiraldnc verify MESH PROGRAM --radius R [--scallop H] [--allowance A] [--grid G] [--report verify.json]
// [--png errormap.png]`: cuts the program (read by the G-code module, exactly what would be sent; or the
// simulator's trace CSV, detected by its header) into a Z-map and compares it with the design mesh.
// Exit 2 for a program that does not parse or a mesh that does not load, with the reason; 0 otherwise (the
// verdict is in the report: gouges and rapids through material are also logged as warnings).
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "app/commands/command_table.h"
#include "app/jobs/verify_report.h"
#include "app/threads_option.h"
#include "common/atomic_file.h"
#include "common/error.h"
#include "common/log.h"
#include "engine/gcode/program_reader.h"
#include "engine/mesh/mesh_loader.h"
#include "engine/verify/error_map_png.h"
#include "engine/verify/trace_csv.h"
#include "engine/verify/verify_run.h"

namespace app {
namespace {

struct VerifyOptions {
  std::string mesh, program, report, png, title;
  std::optional<double> scallop_mm, allowance_mm;
  engine::VerifyRequest request;
};

nlohmann::json report_json(const VerifyOptions& o, const engine::VerifyResult& r, const std::string& source) {
  const engine::ErrorStats& s = r.stats;
  nlohmann::json j = verify_stats_json(r);
  j.update({{"mesh", o.mesh},
            {"program", o.program},
            {"source", source},
            {"cutter", o.request.cutter},
            {"radius_mm", o.request.radius_mm},
            {"undercut_pct", s.undercut_pct},
            {"gouge_pct", s.gouge_pct},
            {"part_cells", s.part_cells},
            {"feed_length_mm", r.totals.feed_length_mm},
            {"rapid_length_mm", r.totals.rapid_length_mm},
            {"moves", r.totals.moves},
            {"retracts", r.totals.retracts},
            {"grid_cells", {r.machined.grid().cells_x, r.machined.grid().cells_y}}});
  j["scallop_mm"] = o.scallop_mm ? nlohmann::json(*o.scallop_mm) : nlohmann::json(nullptr);
  return j;
}

int run_verify(VerifyOptions o) {
  if (o.allowance_mm) {
    o.request.allowance_mm = *o.allowance_mm;
  } else if (o.scallop_mm) {
    o.request.allowance_mm = *o.scallop_mm;  // the scallop asked of the planner is the natural allowance
  } else {
    throw common::InputError("verify: give --allowance (or --scallop, which it then defaults to)");
  }
  engine::check_verify_request(o.request);  // before loading anything: one line for a bad option
  const engine::LoadedMesh design = engine::load_mesh(o.mesh);
  const bool trace = engine::is_trace_csv(o.program);
  if (!trace && !std::filesystem::is_regular_file(o.program)) {
    throw common::InputError(o.program + ": no such program file");
  }
  engine::ReadOptions read;
  read.start_tip_mm = engine::verify_start_tip_mm(design.mesh, o.request);
  const engine::VerifyResult result = engine::verify_moves(design.mesh, o.request, [&](engine::MoveSink& sink) {
    if (trace) {
      engine::read_trace_csv(o.program, sink);
    } else {
      engine::read_program_file_or_throw(o.program, sink, read);
    }
  });
  const std::string source = trace ? "simulator-trace" : "gcode";
  const nlohmann::json report = report_json(o, result, source);
  if (result.stats.rapid_cut_cells > 0) {
    spdlog::warn("verify: a rapid (G0) removed material over {} cells: a crash on the machine",
                 result.stats.rapid_cut_cells);
  }
  if (result.stats.max_overcut_mm > result.stats.gouge_tolerance_mm) {
    spdlog::warn("verify: gouge of {:.4f} mm into the part", result.stats.max_overcut_mm);
  }
  if (!o.png.empty()) {
    const std::string title = o.title.empty() ? std::filesystem::path(o.program).filename().string() : o.title;
    engine::write_error_map_png(o.png, result.machined, result.error_mm, result.stats, title);
  }
  if (o.report.empty()) {
    std::cout << report.dump(2) << "\n";
  } else {
    common::write_file_atomically(o.report, report.dump(2) + "\n");
    std::cout << "verify: max under-cut " << result.stats.max_undercut_mm << " mm ("
              << result.stats.max_undercut_normal_mm << " along the normal), max over-cut "
              << result.stats.max_overcut_mm << " mm, " << result.stats.within_allowance_pct << " % within "
              << result.stats.allowance_mm << " mm, coverage " << result.stats.coverage_pct << " % -> " << o.report
              << "\n";
  }
  return common::kExitOk;
}

}  // namespace

void add_verify_command(CLI::App& root, CommandTable& table) {
  auto o = std::make_shared<VerifyOptions>();
  CLI::App* sub = root.add_subcommand("verify", "Simulate a program on a Z-map and compare the cut with the mesh");
  sub->add_option("MESH", o->mesh, "Design mesh (.stl .obj .ply .off)")->required();
  sub->add_option("PROGRAM", o->program, "802D program, or a simulator trace CSV (detected by its header)")->required();
  sub->add_option("--radius", o->request.radius_mm, "Cutter radius in mm")->required();
  sub->add_option("--scallop", o->scallop_mm, "Scallop height the program was planned for (mm)");
  sub->add_option("--allowance", o->allowance_mm, "Allowed under-cut in mm (default: --scallop)");
  sub->add_option("--grid", o->request.grid_mm, "Z-map cell size in mm (default: part size / 1000)");
  sub->add_option("--report", o->report, "Write the JSON report here (default: print it)");
  sub->add_option("--png", o->png, "Write the error-map picture here");
  sub->add_option("--title", o->title, "Title printed on the picture (default: the program's file name)");
  sub->add_option("--cutter", o->request.cutter, "ball | flat | bull")->capture_default_str();
  sub->add_option("--corner-radius", o->request.corner_radius_mm, "Corner radius of a bull-nose cutter (mm)");
  sub->add_option("--gouge-tolerance", o->request.gouge_tolerance_mm, "Over-cut below this is rounding, not gouge (mm)")
      ->capture_default_str();
  sub->add_option("--stock", o->request.stock_mm, "Stock top above the part's highest point (mm)")
      ->capture_default_str();
  add_threads_option(*sub);
  table.push_back({sub, [o]() { return run_verify(*o); }});
}

}  // namespace app
