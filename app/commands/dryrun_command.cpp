// `spiraldnc dryrun [MESH] ...`: plan -> post -> simulator on a pty -> stream -> verify what it executed
// (app/jobs/dryrun_job.h). With no MESH: the bundled sample, the README's first command.
#include <memory>

#include "app/commands/command_table.h"
#include "app/jobs/dryrun_job.h"

namespace app {

void add_dryrun_command(CLI::App& root, CommandTable& table) {
  auto args = std::make_shared<DryrunArgs>();
  CLI::App* c = root.add_subcommand("dryrun", "Plan, post, stream to the simulator and verify what it executed");
  add_dryrun_options(*c, *args);
  table.push_back({c, [args]() { return run_dryrun(*args); }});
}

}  // namespace app
