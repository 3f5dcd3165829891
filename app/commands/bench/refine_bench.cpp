#include "app/commands/bench/bench_table.h"

namespace app {

void add_refine_bench(CLI::App& bench, CommandTable& table) {
  table.push_back(not_built_command(bench, "refine", "Curvature, offset and local subdivision of a generated surface"));
}

}  // namespace app
