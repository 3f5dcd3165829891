#pragma once
// The planning job shared by `plan`, `run` and `dryrun`: profiles -> argument checks -> load mesh -> plan
// pipeline -> 802D program (atomically) -> summary. One code path, so what a dry run plans is what
// `plan` and `run` would plan with the same options.
#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "common/machine_profile.h"
#include "common/port_profile.h"
#include "common/tool_profile.h"
#include "engine/mesh/mesh_loader.h"
#include "engine/plan/plan_summary.h"

namespace app {

struct PlanJobArgs {
  std::string mesh, output, report, profile = "siemens-802d", tool, port = "802d-default";
  std::optional<double> radius_mm, feed_mm_per_min, spindle_rpm, safe_z_mm;
  double scallop_mm = 0;
  std::string strategy = "spiral", mode = "exact", interval_model = "eq2", curvature = "principal", stop_after,
              export_offset;
  double spacing_mm = 0, sampling_mm = 0, resume_interval_s = 5;
  std::optional<double> overrun_mm;   // parallel: none = the pipeline's default
  std::optional<double> stock_mm;     // stock top above the part's highest point; none = unknown
  std::string links = "retract";      // spiral corner escapes: retract (the paper) or surface (surface_link.h)
  std::optional<double> link_max_mm;  // longest surface link; none = 4 x the ball radius (two diameters)
  std::optional<int> baud;            // the rate the program will be streamed at (default: the port profile's)
  bool no_coarsen = false, rings = false, arcs = false;
};

struct PlanJobResult {
  engine::PlanSummary summary;
  engine::LoadedMesh design;  // the mesh as planned (verification compares against it)
  common::MachineProfile machine;
  common::ToolProfile tool;
  common::PortProfile port;  // the port profile, with `baud` applied
  double radius_mm = 0;
  std::string line_rate_warning;  // non-empty: the line (at `port.baud`) cannot keep up with the feed
};

/// Declares the planning options on `command`. With `plan_command` also the MESH positional, -o, --report,
/// --stop-after and --export-offset, and --scallop is required; `run` and `dryrun` choose those themselves.
void add_plan_options(CLI::App& command, PlanJobArgs& args, bool plan_command);

/// Runs the job; writes a.output and a.report when set. InputError for bad arguments or input
/// (a.baud not a standard rate among them). The line-rate warning is judged at a.baud when set.
PlanJobResult run_plan_job(const PlanJobArgs& args);

/// One line for the terminal: strategy, CL points, rows, retracts, feed length, time.
std::string plan_summary_line(const engine::PlanSummary& s);

}  // namespace app
