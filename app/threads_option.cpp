#include "app/threads_option.h"

namespace app {

namespace {
unsigned threads_option = 0;
}  // namespace

void add_threads_option(CLI::App& command) {
  command.add_option("--threads", threads_option, "Threads of the computing stages (default: every core)")
      ->check(CLI::Range(1u, 1024u));
}

unsigned requested_threads() { return threads_option; }

}  // namespace app
