#include "app/commands/command_table.h"

namespace app {

void add_bench_command(CLI::App& root, CommandTable& table) {
  table.push_back(not_built_command(root, "bench", "Measure speed and memory of the stages"));
}

}  // namespace app
