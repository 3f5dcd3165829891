#include "app/commands/bench/bench_table.h"

namespace app {

void add_sim_bench(CLI::App& bench, CommandTable& table) {
  table.push_back(not_built_command(bench, "sim", "Simulator memory and rate on a large program"));
}

}  // namespace app
