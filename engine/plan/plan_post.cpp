#include "engine/plan/plan_post.h"

#include "engine/geometry/drop_cutter.h"
#include "engine/plan/drop_cutter_probe.h"
#include "engine/plan/probe_segment_guard.h"

namespace engine {

PostResult post_planned_program(const PlanResult& result, const common::MachineProfile& machine,
                                const common::ToolProfile& tool, const PlanPostOptions& options,
                                const std::filesystem::path& program_file) {
  PostSettings settings = post_settings_for(machine, tool, options.program_name);
  settings.spindle_rpm = options.spindle_rpm;
  settings.safe_z_mm = options.safe_z_mm;
  settings.header_comments = options.header_comments;
  const DropCutterProbe probe(*result.drop_cutter);
  GougeGuardOptions check;
  check.tolerance_mm = machine.gouge_tolerance_mm;
  const ProbeSegmentGuard guard(probe, check);
  MergeOptions merge;
  merge.chord_tolerance_mm = machine.chord_tolerance_mm;
  merge.fit_arcs = options.fit_arcs;
  merge.guard = &guard;
  return post_program(result.path, settings, merge, program_file);
}

}  // namespace engine
