#include "app/commands/bench/bench_table.h"

namespace app {

void add_bench_command(CLI::App& root, CommandTable& table) {
  CLI::App* bench = root.add_subcommand("bench", "Measure speed and memory of the stages (one JSON line each)");
  bench->require_subcommand(1, 1);
  add_dropcutter_bench(*bench, table);
  add_refine_bench(*bench, table);
  add_plan_bench(*bench, table);
  add_post_bench(*bench, table);
  add_zmap_bench(*bench, table);
  add_table1_bench(*bench, table);
  add_sim_bench(*bench, table);
  add_stream_bench(*bench, table);
  add_receive_bench(*bench, table);
  add_serve_bench(*bench, table);
  add_faults_bench(*bench, table);
}

}  // namespace app
