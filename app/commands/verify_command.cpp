#include "app/commands/command_table.h"

namespace app {

void add_verify_command(CLI::App& root, CommandTable& table) {
  table.push_back(not_built_command(root, "verify", "Simulate a program on a Z-map and compare the cut with the mesh"));
}

}  // namespace app
