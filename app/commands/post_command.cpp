#include "app/commands/command_table.h"

namespace app {

void add_post_command(CLI::App& root, CommandTable& table) {
  table.push_back(not_built_command(root, "post", "Check or re-post a program in the 802D dialect"));
}

}  // namespace app
