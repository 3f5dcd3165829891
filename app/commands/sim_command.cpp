#include "app/commands/command_table.h"

namespace app {

void add_sim_command(CLI::App& root, CommandTable& table) {
  table.push_back(not_built_command(root, "sim", "Run an 802D-class controller simulator on a pseudo-tty"));
}

}  // namespace app
