#pragma once
// The planner's hand-over to the post-processor (engine/gcode): the settings of a planned job as PostSettings
// and MergeOptions, with the gouge re-check of merged segments answered by the drop-cutter.
#include <filesystem>
#include <memory>

#include "common/machine_profile.h"
#include "common/tool_profile.h"
#include "engine/gcode/post_program.h"
#include "engine/plan/plan_pipeline.h"

namespace engine {

struct PlanPostOptions {
  std::string program_name;  // [0-9A-Za-z_]; InputError otherwise (from the writer)
  double spindle_rpm = 12000;
  double safe_z_mm = 10;
  bool fit_arcs = false;
  std::vector<std::string> header_comments;
};

/// Writes `result.path` to `program_file` (atomically): merged within the machine's
/// chord tolerance, every merge re-checked against the part with `result.drop_cutter` at the gouge tolerance.
PostResult post_planned_program(const PlanResult& result, const common::MachineProfile& machine,
                                const common::ToolProfile& tool, const PlanPostOptions& options,
                                const std::filesystem::path& program_file);

}  // namespace engine
