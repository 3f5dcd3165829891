#include "app/commands/bench/bench_table.h"

namespace app {

void add_stream_bench(CLI::App& bench, CommandTable& table) {
  table.push_back(not_built_command(bench, "stream", "Streaming efficiency and CPU per baud rate"));
}

}  // namespace app
