#pragma once
// `--threads N` on every command that computes (plan, run, dryrun, verify and their benches): the threads the
// parallel stages may use, every core when not given. One command runs per process, so one value serves all;
// main() applies it to the whole process (common::ThreadLimit) before the command's action runs.
#include <CLI/CLI.hpp>

namespace app {

/// Adds `--threads N` (1..1024) to `command`.
void add_threads_option(CLI::App& command);

/// The --threads of the command being run; 0 when not given (every core).
unsigned requested_threads();

}  // namespace app
