#include "app/commands/bench/bench_table.h"

namespace app {

void add_plan_bench(CLI::App& bench, CommandTable& table) {
  table.push_back(not_built_command(bench, "plan", "Plan a generated surface from load to program"));
}

}  // namespace app
