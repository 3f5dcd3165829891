#include "app/commands/command_table.h"

namespace app {

void add_stream_command(CLI::App& root, CommandTable& table) {
  table.push_back(not_built_command(root, "stream", "Drip-feed a program to the control over a serial line"));
}

}  // namespace app
