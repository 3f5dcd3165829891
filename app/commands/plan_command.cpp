#include "app/commands/command_table.h"

namespace app {

void add_plan_command(CLI::App& root, CommandTable& table) {
  table.push_back(not_built_command(root, "plan", "Plan a finishing tool path from a mesh and write an 802D program"));
}

}  // namespace app
