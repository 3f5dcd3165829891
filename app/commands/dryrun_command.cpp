#include "app/commands/command_table.h"

namespace app {

void add_dryrun_command(CLI::App& root, CommandTable& table) {
  table.push_back(not_built_command(root, "dryrun", "Plan, post, stream to the simulator and verify what it executed"));
}

}  // namespace app
