#include "app/commands/bench/bench_table.h"

namespace app {

void add_zmap_bench(CLI::App& bench, CommandTable& table) {
  table.push_back(not_built_command(bench, "zmap", "Cut a generated program into a Z-map"));
}

}  // namespace app
