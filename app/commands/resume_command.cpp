#include "app/commands/command_table.h"

namespace app {

void add_resume_command(CLI::App& root, CommandTable& table) {
  table.push_back(not_built_command(root, "resume", "Resume an interrupted job from its journal with safe re-entry"));
}

}  // namespace app
