#include "app/jobs/plan_job.h"

#include <cctype>
#include <chrono>
#include <cmath>
#include <sstream>

#include "app/threads_option.h"
#include "common/atomic_file.h"
#include "common/error.h"
#include "common/profile_locator.h"
#include "dnc/flow/line_rate.h"
#include "engine/gcode/number_format.h"
#include "engine/gcode/program_name.h"
#include "engine/plan/plan_pipeline.h"
#include "engine/plan/plan_post.h"
#include "spdlog/spdlog.h"

namespace app {
namespace {

std::string number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// The checks a machinist gets as one line each before any work starts (exit 2).
constexpr double kLargestBallRadiusMm = 100;  // as the tool profiles allow
constexpr double kLargestStockMm = 1000;      // more is a units mistake
constexpr double kLongestLinkMm = 1000;       // likewise

void check_arguments(const PlanJobArgs& a, double radius_mm) {
  if (!std::isfinite(radius_mm) || radius_mm <= 0)
    throw common::InputError("--radius " + number(radius_mm) + ": the ball radius must be > 0 mm");
  if (radius_mm > kLargestBallRadiusMm)
    throw common::InputError("--radius " + number(radius_mm) + ": no ball-end cutter is larger than " +
                             number(kLargestBallRadiusMm) + " mm");
  if (!std::isfinite(a.scallop_mm) || a.scallop_mm <= 0 || a.scallop_mm >= radius_mm)
    throw common::InputError("--scallop " + number(a.scallop_mm) +
                             ": the scallop height must be > 0 and < the radius " + number(radius_mm) + " mm");
  if (a.feed_mm_per_min && !(*a.feed_mm_per_min > 0))
    throw common::InputError("--feed " + number(*a.feed_mm_per_min) + ": must be > 0 mm/min");
  if (a.spindle_rpm && !(*a.spindle_rpm > 0))
    throw common::InputError("--spindle " + number(*a.spindle_rpm) + ": must be > 0 rpm");
  if (!(a.resume_interval_s > 0)) throw common::InputError("--resume-every must be > 0 s");
  if (a.stock_mm && !(*a.stock_mm >= 0 && *a.stock_mm <= kLargestStockMm))
    throw common::InputError("--stock " + number(*a.stock_mm) + ": the stock top must be 0 to " +
                             number(kLargestStockMm) + " mm above the part's highest point");
  if (!a.stop_after.empty() && a.stop_after != "subdivide")
    throw common::InputError("--stop-after '" + a.stop_after + "': only 'subdivide' is supported");
  if (a.stop_after.empty() && a.output.empty()) throw common::InputError("-o PROGRAM is required");
  if (!a.stop_after.empty() && a.export_offset.empty())
    throw common::InputError("--stop-after subdivide needs --export-offset FILE.ply");
  if (a.baud && !common::is_standard_baud(*a.baud))
    throw common::InputError("--baud " + std::to_string(*a.baud) + ": not a standard rate");
  if (!a.export_offset.empty() && a.strategy == "parallel")
    throw common::InputError(
        "--export-offset needs --strategy spiral or contour (the parallel strategy has no "
        "offset mesh)");
  if (a.rings && (a.strategy != "vertex-spiral" || a.mode != "exact" || a.no_coarsen))
    throw common::InputError("--rings needs --strategy vertex-spiral, --mode exact and coarsening (not --no-coarsen)");
  if (a.links != "retract" && a.links != "surface")
    throw common::InputError("--links '" + a.links + "': expected retract or surface");
  if (a.links == "surface" && a.strategy != "vertex-spiral")
    throw common::InputError(
        "--links surface needs --strategy vertex-spiral (only its rows end in corner escapes; "
        "the spiral joins its pieces over the surface anyway)");
  if (a.link_max_mm && !(*a.link_max_mm > 0 && *a.link_max_mm <= kLongestLinkMm))
    throw common::InputError("--link-max " + number(*a.link_max_mm) + ": must be > 0 and at most " +
                             number(kLongestLinkMm) + " mm");
  if (a.link_max_mm && a.links != "surface") throw common::InputError("--link-max needs --links surface");
  if (a.overrun_mm && a.strategy != "parallel")
    throw common::InputError("--overrun needs --strategy parallel (the spiral's first row is the offset boundary)");
}

// A part larger than the machine's travel (huge or mis-scaled coordinates: inches read as mm, a scan in um)
// is refused before any planning: no program for it could run.
void check_part_fits_machine(const std::string& mesh, const engine::MeshReport& report,
                             const common::MachineProfile& machine) {
  const double span[3] = {report.bbox_max_mm.x - report.bbox_min_mm.x, report.bbox_max_mm.y - report.bbox_min_mm.y,
                          report.bbox_max_mm.z - report.bbox_min_mm.z};
  const common::AxisLimits* travel[3] = {&machine.x, &machine.y, &machine.z};
  const char* axis = "XYZ";
  for (int i = 0; i < 3; ++i) {
    const double travel_mm = travel[i]->max_mm - travel[i]->min_mm;
    if (!(span[i] <= travel_mm))
      throw common::InputError(mesh + ": the part spans " + number(span[i]) + " mm in " + axis[i] +
                               ", more than the machine's " + number(travel_mm) + " mm of travel (check the units)");
  }
}

// Rapids and retracts go to the part's top (the stock's, when given) plus the profile's clearance, so a part
// of any height plans with default options; --safe-z overrides. A height beyond the Z travel is refused.
double safe_height_mm(const PlanJobArgs& a, double part_top_z_mm, const common::MachineProfile& machine) {
  if (a.safe_z_mm) return *a.safe_z_mm;
  const double top_mm = part_top_z_mm + a.stock_mm.value_or(0);
  const double safe_mm = top_mm + machine.safe_z_mm;
  if (!(safe_mm <= machine.z.max_mm))
    throw common::InputError("the safe height Z" + number(safe_mm) + " (the " + (a.stock_mm ? "stock" : "part") +
                             "'s top Z" + number(top_mm) + " + the profile's safe_z_mm clearance " +
                             number(machine.safe_z_mm) + ") is above the machine's Z travel (z_max_mm " +
                             number(machine.z.max_mm) + "): lower the part in its frame or give --safe-z");
  return safe_mm;
}

}  // namespace

PlanJobResult run_plan_job(const PlanJobArgs& a) {
  const auto t0 = std::chrono::steady_clock::now();
  const common::MachineProfile machine =
      common::load_machine_profile(common::locate_profile(common::ProfileKind::Machine, a.profile));
  const common::ToolProfile tool = common::load_tool_profile(
      common::locate_profile(common::ProfileKind::Tool, a.tool.empty() ? machine.tool : a.tool));
  if (tool.shape != common::CutterShape::Ball)
    throw common::InputError("tool '" + tool.name + "': the planner needs a ball-end cutter");
  const double radius_mm = a.radius_mm.value_or(tool.radius_mm);
  check_arguments(a, radius_mm);

  engine::PlanRequest request;
  request.radius_mm = radius_mm;
  request.scallop_mm = a.scallop_mm;
  request.strategy = engine::parse_plan_strategy(a.strategy);
  request.mode = engine::parse_refine_mode(a.mode);
  request.model = engine::parse_interval_model(a.interval_model);
  request.curvature = engine::parse_curvature_measure(a.curvature);
  request.vertex_limit = machine.vertex_limit;
  request.coarsen = !a.no_coarsen;
  request.ring_align = a.rings;
  request.path.feed_mm_per_min = a.feed_mm_per_min.value_or(machine.feed_mm_per_min);
  request.path.plunge_feed_mm_per_min = std::min(machine.plunge_feed_mm_per_min, request.path.feed_mm_per_min);
  request.path.resume_interval_s = a.resume_interval_s;
  request.path.surface_links = a.links == "surface";
  request.path.link_max_mm = a.link_max_mm;
  request.path.gouge.tolerance_mm = machine.gouge_tolerance_mm;
  request.rapid_mm_per_min = machine.rapid_mm_per_min;
  request.parallel_spacing_mm = a.spacing_mm;
  request.parallel_sampling_mm = a.sampling_mm;
  request.parallel_overrun_mm = a.overrun_mm;
  request.stop_after_subdivide = !a.stop_after.empty();
  if (request.path.feed_mm_per_min > machine.max_feed_mm_per_min)
    throw common::InputError("--feed " + number(request.path.feed_mm_per_min) + " is above the machine's " +
                             number(machine.max_feed_mm_per_min) + " mm/min");

  const auto t_load = std::chrono::steady_clock::now();
  engine::MeshLoadOptions load_options;
  load_options.vertex_limit = machine.vertex_limit;  // refuse a 10M-triangle file before reading it whole
  engine::LoadedMesh loaded = engine::load_mesh(a.mesh, load_options);
  const double load_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_load).count();
  check_part_fits_machine(a.mesh, loaded.report, machine);
  if (a.stock_mm) {
    request.path.set_stock(loaded.report.bbox_max_mm.z, *a.stock_mm, machine.approach_clearance_mm);
  }
  request.path.safe_z_mm = safe_height_mm(a, loaded.report.bbox_max_mm.z, machine);
  engine::PlanResult result = engine::run_plan_pipeline(loaded.mesh, request);
  engine::PlanSummary& s = result.summary;
  s.triangles_in = static_cast<std::size_t>(loaded.report.triangles_in);
  s.stage_seconds.insert(s.stage_seconds.begin(), {"load", load_s});

  if (!a.export_offset.empty()) engine::export_offset_ply(*result.refined, a.export_offset);
  common::PortProfile port = common::load_port_profile(common::locate_profile(common::ProfileKind::Port, a.port));
  if (a.baud) port.baud = *a.baud;  // the line-rate warning must judge the rate the program is sent at
  std::string warning;
  if (!request.stop_after_subdivide) {
    const auto t_write = std::chrono::steady_clock::now();
    engine::PlanPostOptions post;
    const std::string stem = std::filesystem::path(a.output).stem().string();
    post.program_name = engine::program_name_from_stem(stem, machine.program_name_max_chars);
    std::string upper_stem;
    for (const char c : stem) upper_stem += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    if (post.program_name != upper_stem)
      spdlog::warn(
          "program name {} made from the file name '{}' (the control takes [0-9A-Z_], {} characters at "
          "most, the first two letters)",
          post.program_name, stem, machine.program_name_max_chars);
    post.spindle_rpm = a.spindle_rpm.value_or(machine.spindle_rpm);
    post.safe_z_mm = request.path.safe_z_mm;
    post.fit_arcs = a.arcs;
    post.header_comments = {"spiraldnc plan " + s.strategy + " " + s.mode + " r=" + number(radius_mm) +
                            " h=" + number(a.scallop_mm) + " tool " + tool.name};
    if (const auto approach_z = request.path.approach_z_mm()) {  // what the rapids below the safe height assume
      post.header_comments.push_back("stock top Z" + number(*request.path.stock_top_z_mm) + ": entries rapid to Z" +
                                     number(*approach_z) + ", then plunge");
    }
    const engine::PostResult posted = engine::post_planned_program(result, machine, tool, post, a.output);
    s.program_bytes = posted.report.bytes;
    s.program_blocks = posted.report.blocks;
    s.estimated_time_s = posted.report.machining_time_s;
    warning = dnc::line_rate_warning(posted.report, port);
    if (!warning.empty()) spdlog::warn("{}", warning);
    s.stage_seconds.emplace_back("post",
                                 std::chrono::duration<double>(std::chrono::steady_clock::now() - t_write).count());
  }
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  s.peak_memory_mb = engine::peak_memory_mb();
  const std::string json = engine::plan_summary_json(s);
  if (!a.report.empty()) common::write_file_atomically(a.report, json);
  PlanJobResult out{std::move(result.summary), std::move(loaded), machine, tool, port, radius_mm, warning};
  return out;
}

void add_plan_options(CLI::App& c, PlanJobArgs& a, bool plan_command) {
  auto* args = &a;
  if (plan_command) {
    c.add_option("mesh", args->mesh, "Design mesh (.stl .obj .ply .off), mm, faces towards +Z")->required();
    c.add_option("-o,--output", args->output, "802D program to write (atomically)");
    c.add_option("--report", args->report, "JSON report to write");
    c.add_option("--stop-after", args->stop_after, "Stop after a stage: subdivide");
    c.add_option("--export-offset", args->export_offset, "Write the refined offset mesh (CL points) as PLY");
  }
  c.add_option("--radius", args->radius_mm, "Ball radius r in mm (default: the tool profile's)");
  add_threads_option(c);
  auto* scallop = c.add_option("--scallop", args->scallop_mm, "Scallop height h in mm (0 < h < r)");
  if (plan_command) scallop->required();
  c.add_option("--strategy", args->strategy,
               "spiral (one continuous spiral per area along levels of the CL surface), vertex-spiral (paper Sec. "
               "3: through the offset mesh's vertices), parallel (drive planes, zig-zag) or contour (closed loops "
               "along the same levels)");
  c.add_option("--mode", args->mode, "exact (no gouge, drop-cutter checked) or paper (the seed's positions)");
  c.add_option("--interval", args->interval_model, "Path interval model: eq2 (exact), eq3 (flat), eq4");
  c.add_option("--curvature", args->curvature,
               "Curvature the interval is judged by: principal (the most convex direction) or mean (Eq. 1)");
  c.add_option("--feed", args->feed_mm_per_min, "Cutting feed in mm/min (default: profile [job])");
  c.add_option("--spindle", args->spindle_rpm, "Spindle speed in rpm (default: profile [job])");
  c.add_option("--safe-z", args->safe_z_mm,
               "Tip Z of retracts and rapids (default: the part's or stock's top + the profile's safe_z_mm)");
  c.add_option("--profile", args->profile, "Machine profile NAME or PATH");
  c.add_option("--tool", args->tool, "Tool profile NAME or PATH (default: the machine profile's)");
  c.add_option("--spacing", args->spacing_mm, "Parallel: drive plane spacing in mm (default: Eq. 3)");
  c.add_option("--sampling", args->sampling_mm, "Parallel: drop-cutter step along a plane (default: spacing/4)");
  c.add_option("--overrun", args->overrun_mm,
               "Parallel: how far the ball centre may pass the part's outline in mm (default: 0.9 x the radius, "
               "so the contact reaches the outline of a steep rim)");
  c.add_option("--stock", args->stock_mm,
               "Stock top above the part's highest point in mm, as verify's --stock: entries rapid down to the "
               "profile's approach_clearance_mm above it and plunge from there (default: plunge from the safe Z)");
  c.add_option("--links", args->links,
               "Spiral corner escapes: retract (the paper: safe height and plunge) or surface (feed over the cut "
               "surface where a short chain of cut vertices reaches the new row)");
  c.add_option("--link-max", args->link_max_mm,
               "With --links surface: longest link in mm (default: 4 x the radius); a link is also no longer than "
               "the feed covers while the plunge it saves would take");
  c.add_option("--resume-every", args->resume_interval_s, "Resume marks at least every this many s of cutting");
  c.add_option("--port-profile", args->port, "Port profile NAME or PATH (line-rate warning; streaming)");
  c.add_flag("--arcs", args->arcs, "Fit G2/G3 arcs within the chord tolerance when posting");
  c.add_flag("--no-coarsen", args->no_coarsen,
             "Keep dense meshes as they are (no edge collapse or remeshing towards L)");
  c.add_flag("--rings", args->rings,
             "Exact mode: rows on rings parallel to the boundary instead of the isotropic remesh (shorter path; "
             "see docs/reference/offset.md for its limits)");
}

std::string plan_summary_line(const engine::PlanSummary& s) {
  std::ostringstream out;
  out << s.strategy << " " << s.mode << ": " << s.cl_points << " CL points, " << s.rows << " rows, " << s.retracts
      << " retracts, " << s.corner_escapes << " corner escapes"
      << (s.surface_links ? " (" + std::to_string(s.surface_links) + " linked over the surface)" : std::string())
      << (s.strategy == "spiral" ? ", " + std::to_string(s.chains) + " spirals" : std::string())
      << (s.strategy == "spiral" || s.strategy == "contour"
              ? ", " + std::to_string(s.levels) + " levels, " + std::to_string(s.coverage_spurs) + " coverage spurs"
              : std::string())
      << (s.coverage_left ? ", " + std::to_string(s.coverage_left) +
                                " sampled points of the part left over the allowance (where the ball cannot reach, "
                                "or no row point lies near: verify the cut)"
                          : std::string())
      << ", feed " << s.feed_length_mm << " mm, " << s.machining_time_s << " s machining at the programmed feed"
      << (s.estimated_time_s > 0 ? " (" + engine::format_decimal(s.estimated_time_s, 1) + " s with the accelerations)"
                                 : std::string())
      << ", area left out " << s.area_left_out_mm2 << " mm2, " << s.seconds << " s";
  return out.str();
}

}  // namespace app
