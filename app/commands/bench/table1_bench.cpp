// `spiraldnc bench table1`: the paper's Table 1, regenerated. For each shipped surface (data/concave.stl,
// data/convex.stl, data/face.stl) with the paper's cutter radius / scallop / allowance:
//   spiral | vertex spiral (rings, paper mode) | parallel at the spiral's path length | parallel at the same scallop
// planned by the plan pipeline, cut into a Z-map (verify_moves) and compared with the design. Writes the
// table to --out (docs/table1.md) and one error map per row beside it (docs/table1/<surface>-<method>.png);
// prints one JSON line per row. `--write-data DIR` regenerates the shipped STL files (and the dry-run
// sample, data/sample-part.stl) from engine/mesh/height_field_mesh.h and exits.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/commands/bench/bench_report.h"
#include "app/commands/bench/bench_table.h"
#include "app/threads_option.h"
#include "common/atomic_file.h"
#include "common/error.h"
#include "common/log.h"
#include "common/machine_profile.h"
#include "engine/mesh/height_field_mesh.h"
#include "engine/mesh/mesh_loader.h"
#include "engine/mesh/mesh_writer.h"
#include "engine/plan/plan_pipeline.h"
#include "engine/verify/design_raster.h"
#include "engine/verify/error_map_png.h"
#include "engine/verify/verify_run.h"

namespace app {
namespace {

// Every path starts from the stock the Z-map starts from, and its entries plunge from the profile's approach
// clearance above it (`plan --stock`), for both strategies alike.
const double kStockMm = engine::VerifyRequest{}.stock_mm;
const double kApproachClearanceMm = common::MachineProfile{}.approach_clearance_mm;

struct Table1Options {
  std::string data_dir = "data", out = "docs/table1.md", write_data, only;
  double grid_mm = 0.1;
  int cells = 100;  // --write-data: height-field cells per side
};

struct Case {
  const char* surface;  // data/<surface>.stl
  const char* named;    // make_named_surface name it is generated from
  const char* label;
  double radius_mm, scallop_mm, allowance_mm;
  const char* paper;  // the paper's Table 1 row, for comparison
};

constexpr Case kCases[] = {
    {"concave", "bowl", "Concave surface", 4, 0.05, 0.08, "drive plane 2,112.19 mm: 0~0.208; proposed 2,098.12 mm: -"},
    {"face", "face", "Face surface (cutter R1)", 1, 0.2, 0.2,
     "drive plane 6,609.86 mm: 0~0.449; proposed 6,591.49 mm: -"},
    {"convex", "dome", "Convex surface", 4, 0.01, 0.019, "drive plane 2,010.45 mm: 0~0.601; proposed 2,007.69 mm: -"},
};

struct Row {
  std::string method, png;
  double spacing_mm = 0;  // parallel only
  double scallop_mm = 0;  // the searched spiral row only: the h it was planned for
  engine::PlanSummary plan;
  double plan_seconds = 0;
  engine::VerifyResult verify;
};

std::string fixed(double v, int decimals) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", decimals, v);
  return b;
}

engine::TriMesh sample_part(int cells) {
  // The face-like part scaled to 40 x 40 mm (heights too): small enough for a quick dry run.
  engine::TriMesh mesh = engine::make_named_surface("face", cells);
  for (const auto v : mesh.vertices()) mesh.set_point(v, mesh.point(v) * 0.4);
  mesh.update_normals();
  return mesh;
}

int write_data(const Table1Options& o) {
  std::filesystem::create_directories(o.write_data);
  for (const Case& c : kCases) {
    const auto path = std::filesystem::path(o.write_data) / (std::string(c.surface) + ".stl");
    engine::write_mesh(engine::make_named_surface(c.named, o.cells), path);
    std::cout << "wrote " << path.string() << "\n";
  }
  const auto sample = std::filesystem::path(o.write_data) / "sample-part.stl";
  engine::write_mesh(sample_part(40), sample);
  std::cout << "wrote " << sample.string() << "\n";
  return common::kExitOk;
}

Row plan_and_verify(const engine::TriMesh& design, const Case& c, const std::string& method,
                    engine::PlanRequest request, const Table1Options& o) {
  Row row;
  row.method = method;
  row.spacing_mm = request.parallel_spacing_mm;
  const auto t = std::chrono::steady_clock::now();
  engine::PlanResult planned = engine::run_plan_pipeline(design, request);
  row.plan_seconds = seconds_since(t);
  row.plan = planned.summary;
  engine::VerifyRequest v;
  v.radius_mm = c.radius_mm;
  v.allowance_mm = c.allowance_mm;
  v.grid_mm = o.grid_mm;
  row.verify = engine::verify_moves(design, v, [&](engine::MoveSink& sink) { planned.path.replay(sink); });
  spdlog::info("table1 {}: {} spacing {:.3f}: {:.0f} mm, plan {:.1f} s, verify {:.1f} s", c.surface, method,
               row.spacing_mm, row.plan.feed_length_mm, row.plan_seconds, row.verify.seconds);
  return row;
}

engine::PlanRequest base_request(const engine::TriMesh& design, const Case& c) {
  engine::PlanRequest r;
  r.radius_mm = c.radius_mm;
  r.scallop_mm = c.scallop_mm;
  r.path.radius_mm = c.radius_mm;
  const double top_mm = engine::mesh_bounds(design).z_max_mm;
  r.path.safe_z_mm = top_mm + 5;
  r.path.set_stock(top_mm, kStockMm, kApproachClearanceMm);
  return r;
}

bool meets_allowance(const Row& r) { return r.verify.stats.within_allowance_pct >= 100.0; }

// "Goal check: <spiral row> meets the allowance ...; its length is x the widest parallel ... (goal met)."
std::string goal_line(const Row& spiral, const Row& widest, double allowance_mm) {
  const bool meets = spiral.verify.stats.max_undercut_mm <= allowance_mm;
  const bool no_gouge = spiral.verify.stats.max_overcut_mm <= spiral.verify.stats.gouge_tolerance_mm;
  const bool parallel_meets = meets_allowance(widest);
  const double ratio = spiral.plan.feed_length_mm / widest.plan.feed_length_mm;
  const bool goal = meets && no_gouge && (!parallel_meets || ratio <= 1);
  std::ostringstream md;
  md << "Goal check: " << spiral.method << " " << (meets ? "meets" : "does NOT meet") << " the allowance everywhere "
     << "(max under-cut " << fixed(spiral.verify.stats.max_undercut_mm, 4) << " mm), "
     << (no_gouge ? "no gouge beyond " : "gouges beyond ") << fixed(spiral.verify.stats.gouge_tolerance_mm, 3)
     << " mm; ";
  if (parallel_meets) {
    md << "its length is " << fixed(ratio, 2) << " x the widest parallel path that meets the allowance";
  } else {  // nothing to be shorter than: no parallel spacing tried meets the allowance at all
    md << "no parallel spacing tried meets the allowance (the narrowest, " << fixed(widest.spacing_mm, 3)
       << " mm, still leaves " << fixed(widest.verify.stats.max_undercut_mm, 4) << " mm)";
  }
  md << " (" << (goal ? "goal met" : "goal NOT met") << ").\n";
  return md.str();
}

// The goal's yardstick: the widest parallel spacing whose path meets the allowance everywhere (bisection
// between a spacing that meets it and one that does not, 5 halvings: within 3 % of the bracket).
Row widest_parallel_meeting_allowance(const engine::TriMesh& design, const Case& c, const Table1Options& o,
                                      engine::PlanRequest parallel, double start_spacing_mm, const Row& eq3) {
  const std::string method = "parallel, widest meeting the allowance";
  if (meets_allowance(eq3)) {
    Row r = eq3;
    r.method = method;
    return r;
  }
  double fails = eq3.spacing_mm, meets = std::min(start_spacing_mm, fails);
  Row best;
  for (int k = 0; k < 2; ++k) {  // make sure the lower end meets it (two tries: plans get slow)
    parallel.parallel_spacing_mm = meets;
    best = plan_and_verify(design, c, method, parallel, o);
    if (meets_allowance(best)) break;
    fails = meets;
    meets *= 0.7;
  }
  if (!meets_allowance(best)) {
    best.method = "parallel, narrowest tried (none met the allowance)";
    return best;
  }
  for (int k = 0; k < 5; ++k) {
    parallel.parallel_spacing_mm = 0.5 * (meets + fails);
    Row trial = plan_and_verify(design, c, method, parallel, o);
    if (meets_allowance(trial)) {
      meets = parallel.parallel_spacing_mm;
      best = std::move(trial);
    } else {
      fails = parallel.parallel_spacing_mm;
    }
  }
  return best;
}

// The same yardstick for a spiral (`spiral` as planned for `at_h`, named `name`): the largest scallop height it
// may be planned for and still meet the allowance (bisection as above, from the case's h; up to 2 h, or down
// to 0.3 h when h itself leaves too much).
Row widest_spiral_meeting_allowance(const engine::TriMesh& design, const Case& c, const Table1Options& o,
                                    engine::PlanRequest spiral, const Row& at_h, const std::string& name) {
  const std::string method = name + ", widest scallop meeting the allowance";
  auto plan_at = [&](double h) {
    spiral.scallop_mm = h;
    Row r = plan_and_verify(design, c, method, spiral, o);
    r.scallop_mm = h;
    return r;
  };
  double meets = c.scallop_mm, fails = 2 * c.scallop_mm;
  Row best = at_h;
  if (meets_allowance(at_h)) {
    Row top = plan_at(fails);
    if (meets_allowance(top)) return top;
    best.method = method;  // at_h itself, named for this row
    best.scallop_mm = c.scallop_mm;
  } else {
    fails = c.scallop_mm;
    for (meets = 0.7 * c.scallop_mm;; meets *= 0.7) {
      best = plan_at(meets);
      if (meets_allowance(best)) break;
      fails = meets;
      if (meets < 0.3 * c.scallop_mm) {
        best.method = name + ", smallest scallop tried (none met the allowance)";
        return best;
      }
    }
  }
  for (int k = 0; k < 5; ++k) {  // as many halvings as the parallel search
    Row trial = plan_at(0.5 * (meets + fails));
    if (meets_allowance(trial)) {
      meets = 0.5 * (meets + fails);
      best = std::move(trial);
    } else {
      fails = 0.5 * (meets + fails);
    }
  }
  return best;
}

std::vector<Row> run_case(const engine::TriMesh& design, const Case& c, const Table1Options& o) {
  std::vector<Row> rows;
  // The default spiral (along levels of the CL surface), then the paper's vertex spiral with rings and in
  // the paper's own positions.
  engine::PlanRequest spiral = base_request(design, c);
  rows.push_back(plan_and_verify(design, c, "spiral", spiral, o));
  engine::PlanRequest rings = spiral;
  rings.strategy = engine::PlanStrategy::vertex_spiral;
  rings.ring_align = true;
  rows.push_back(plan_and_verify(design, c, "vertex spiral exact, rings", rings, o));
  rows.push_back(widest_spiral_meeting_allowance(design, c, o, spiral, rows[0], "spiral"));
  rows.push_back(widest_spiral_meeting_allowance(design, c, o, rings, rows[1], "vertex spiral exact, rings"));
  engine::PlanRequest paper = spiral;
  paper.strategy = engine::PlanStrategy::vertex_spiral;
  paper.mode = engine::RefineMode::paper;
  rows.push_back(plan_and_verify(design, c, "vertex spiral paper mode", paper, o));
  // Parallel at the spiral's length: path length is close to area / spacing, so scale the spacing by the
  // length ratio until within 1 % (a few plans).
  engine::PlanRequest parallel = base_request(design, c);
  parallel.strategy = engine::PlanStrategy::parallel;
  const double target = rows[0].plan.feed_length_mm;
  double spacing = rows[0].plan.interval_flat_mm;
  Row matched;
  for (int k = 0; k < 5; ++k) {
    parallel.parallel_spacing_mm = spacing;
    matched = plan_and_verify(design, c, "parallel, same length", parallel, o);
    const double ratio = matched.plan.feed_length_mm / target;
    if (std::abs(ratio - 1) < 0.01) break;
    spacing *= ratio;
  }
  rows.push_back(std::move(matched));
  const double same_length_spacing = parallel.parallel_spacing_mm;
  parallel.parallel_spacing_mm = rows[0].plan.interval_flat_mm;  // Eq. 3 at the same scallop
  rows.push_back(plan_and_verify(design, c, "parallel, same scallop", parallel, o));
  rows.push_back(widest_parallel_meeting_allowance(design, c, o, parallel, same_length_spacing, rows.back()));
  return rows;
}

std::string table_markdown(const std::vector<std::pair<const Case*, std::vector<Row>>>& all, const Table1Options& o) {
  std::ostringstream md;
  md << "# Table 1, regenerated\n\n"
     << "The paper's Table 1 (Sec. 4) on the project's own surfaces (data/, 100 x 100 mm height fields from "
        "engine/mesh/height_field_mesh.h), planned by the plan pipeline and verified on a Z-map of "
     << o.grid_mm << " mm cells (engine/verify, exact swept-ball envelope).\n"
     << "Regenerate: `spiraldnc bench table1` (from the repository root; writes this file and docs/table1/*.png).\n\n"
     << "Under-cut = machined - design where positive (material left), over-cut = its negative part (gouge), "
        "within = cells with -0.002 <= error <= allowance. Planning time is wall time on the machine that ran the "
        "bench.\n\n"
     << "Every path starts from the Z-map's stock, " << kStockMm << " mm above the part, with "
     << "rapids at 5 mm above the part; entries rapid down to " << kApproachClearanceMm
     << " mm above the stock and plunge from there (`plan --stock`); the plunges count as path length.\n\n";
  for (const auto& [c, rows] : all) {
    md << "## " << c->label << ": cutter radius " << c->radius_mm << " mm, scallop " << c->scallop_mm
       << " mm, allowance " << c->allowance_mm << " mm\n\n"
       << "Paper: " << c->paper << "\n\n"
       << "| method | spacing (mm) | path length (mm) | max under-cut (mm) | max over-cut (mm) | within allowance "
          "(%) | coverage (%) | retractions | planning time (s) | error map |\n"
       << "|---|---|---|---|---|---|---|---|---|---|\n";
    for (const Row& r : rows) {
      md << "| " << r.method << " | "
         << (r.spacing_mm > 0 ? fixed(r.spacing_mm, 3) : (r.scallop_mm > 0 ? "h = " + fixed(r.scallop_mm, 4) : "-"))
         << " | " << fixed(r.plan.feed_length_mm, 1) << " | " << fixed(r.verify.stats.max_undercut_mm, 4) << " | "
         << fixed(r.verify.stats.max_overcut_mm, 4) << " | " << fixed(r.verify.stats.within_allowance_pct, 2) << " | "
         << fixed(r.verify.stats.coverage_pct, 2) << " | " << r.plan.retracts << " | " << fixed(r.plan_seconds, 2)
         << " | [png](" << r.png << ") |\n";
    }
    // The goal, judged from the rows above: spiral exact meets the allowance with zero gouge and is
    // no longer than the widest parallel path that meets it. Also said of the ring-aligned spiral (row 2) and
    // of both spirals at the widest scallop meeting the allowance (rows 3 and 4, the parallel yardstick's
    // counterparts).
    const Row& widest = rows.back();
    md << "\n";
    for (const Row* spiral : {&rows[0], &rows[1], &rows[2], &rows[3]})
      md << goal_line(*spiral, widest, c->allowance_mm);
    md << "\n";
  }
  return md.str();
}

int run_table1(const Table1Options& o) {
  if (!o.write_data.empty()) return write_data(o);
  const std::filesystem::path out(o.out);
  const std::filesystem::path png_dir = out.parent_path() / out.stem();
  std::filesystem::create_directories(png_dir);
  std::vector<std::pair<const Case*, std::vector<Row>>> all;
  for (const Case& c : kCases) {
    if (!o.only.empty() && ("," + o.only + ",").find("," + std::string(c.surface) + ",") == std::string::npos) continue;
    const engine::LoadedMesh design =
        engine::load_mesh(std::filesystem::path(o.data_dir) / (std::string(c.surface) + ".stl"));
    std::vector<Row> rows = run_case(design.mesh, c, o);
    for (Row& r : rows) {
      std::string slug = std::string(c.surface) + "-" + r.method;
      for (char& ch : slug) ch = std::isalnum(static_cast<unsigned char>(ch)) ? ch : '-';
      while (slug.find("--") != std::string::npos) slug.erase(slug.find("--"), 1);
      r.png = (out.stem() / (slug + ".png")).string();
      const std::string title = std::string(c.surface) + ": " + r.method + " r" + fixed(c.radius_mm, 0) + " h" +
                                fixed(r.scallop_mm > 0 ? r.scallop_mm : c.scallop_mm, 3);
      engine::write_error_map_png(png_dir / (slug + ".png"), r.verify.machined, r.verify.error_mm, r.verify.stats,
                                  title);
      const nlohmann::json line = {{"bench", "table1"},
                                   {"surface", c.surface},
                                   {"method", r.method},
                                   {"path_length_mm", r.plan.feed_length_mm},
                                   {"max_undercut_mm", r.verify.stats.max_undercut_mm},
                                   {"max_overcut_mm", r.verify.stats.max_overcut_mm},
                                   {"within_allowance_pct", r.verify.stats.within_allowance_pct},
                                   {"retracts", r.plan.retracts},
                                   {"planning_seconds", r.plan_seconds},
                                   {"verify_seconds", r.verify.seconds}};
      print_bench_line(line);
    }
    all.emplace_back(&c, std::move(rows));
    // Rewritten after every surface, so a long run leaves the finished surfaces on disk.
    common::write_file_atomically(out, table_markdown(all, o));
  }
  return common::kExitOk;
}

}  // namespace

void add_table1_bench(CLI::App& bench, CommandTable& table) {
  auto o = std::make_shared<Table1Options>();
  CLI::App* sub = bench.add_subcommand("table1", "Reproduce the paper's Table 1 into docs/table1.md");
  add_threads_option(*sub);
  sub->add_option("--data", o->data_dir, "Folder of concave.stl, convex.stl, face.stl")->capture_default_str();
  sub->add_option("--out", o->out, "Markdown table to write (PNGs go to <out folder>/<out stem>/)")
      ->capture_default_str();
  sub->add_option("--grid", o->grid_mm, "Z-map cell size in mm")->capture_default_str();
  sub->add_option("--only", o->only, "Run these surfaces only (comma list of concave, face, convex)");
  sub->add_option("--write-data", o->write_data, "Regenerate the data STL files into DIR and exit");
  sub->add_option("--cells", o->cells, "Height-field cells per side for --write-data")->capture_default_str();
  table.push_back({sub, [o]() { return run_table1(*o); }});
}

}  // namespace app
