#include "app/commands/bench/bench_table.h"

namespace app {

void add_post_bench(CLI::App& bench, CommandTable& table) {
  table.push_back(not_built_command(bench, "post", "Post-process a dense path: blocks, bytes and merge factor"));
}

}  // namespace app
