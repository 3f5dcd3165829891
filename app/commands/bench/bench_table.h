#pragma once
// `spiraldnc bench <what>`: one file per benchmark in app/commands/bench/, each printing one JSON line
// of figures on stdout (docs/benchmarks.md records them with the command that reproduces them).
#include "app/commands/command_table.h"

namespace app {

void add_dropcutter_bench(CLI::App& bench, CommandTable& table);  // drop-cutter points/s
void add_refine_bench(CLI::App& bench, CommandTable& table);      // curvature + offset + subdivision
void add_plan_bench(CLI::App& bench, CommandTable& table);        // load to program, end to end
void add_post_bench(CLI::App& bench, CommandTable& table);        // merge factor, bytes, blocks
void add_zmap_bench(CLI::App& bench, CommandTable& table);        // Z-map cut rate
void add_table1_bench(CLI::App& bench, CommandTable& table);      // the paper's Table 1 -> docs/table1.md
void add_sim_bench(CLI::App& bench, CommandTable& table);         // simulator memory on a large program
void add_stream_bench(CLI::App& bench, CommandTable& table);      // line efficiency and CPU per baud
void add_receive_bench(CLI::App& bench, CommandTable& table);     // receive from the control at the line rate
void add_serve_bench(CLI::App& bench, CommandTable& table);       // one service, many machines at once
void add_faults_bench(CLI::App& bench, CommandTable& table);      // interrupted jobs resumed, judged

}  // namespace app
