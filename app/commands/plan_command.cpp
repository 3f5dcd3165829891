// `spiraldnc plan MESH -o PROGRAM --radius R --scallop H ...`: load a mesh, plan a spiral (or parallel) finishing
// path with the requested scallop height, write an 802D program and a JSON report (app/jobs/plan_job.h).
#include <iostream>
#include <memory>

#include "app/commands/command_table.h"
#include "app/jobs/plan_job.h"
#include "common/error.h"

namespace app {

void add_plan_command(CLI::App& root, CommandTable& table) {
  auto args = std::make_shared<PlanJobArgs>();
  CLI::App* c = root.add_subcommand("plan", "Plan a finishing tool path from a mesh and write an 802D program");
  add_plan_options(*c, *args, true);
  table.push_back({c, [args]() {
                     const PlanJobResult result = run_plan_job(*args);
                     std::cout << plan_summary_line(result.summary) << "\n";
                     return common::kExitOk;
                   }});
}

}  // namespace app
