#include "app/commands/bench/bench_table.h"

namespace app {

void add_table1_bench(CLI::App& bench, CommandTable& table) {
  table.push_back(not_built_command(bench, "table1", "Reproduce the paper's Table 1 into docs/table1.md"));
}

}  // namespace app
