#include "app/commands/bench/bench_table.h"

namespace app {

void add_dropcutter_bench(CLI::App& bench, CommandTable& table) {
  table.push_back(not_built_command(bench, "dropcutter", "Drop a ball cutter on a grid over a mesh"));
}

}  // namespace app
