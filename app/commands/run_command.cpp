#include "app/commands/command_table.h"

namespace app {

void add_run_command(CLI::App& root, CommandTable& table) {
  table.push_back(not_built_command(root, "run", "Plan a mesh and stream the program straight to the mill"));
}

}  // namespace app
