// spiraldnc: spiral finishing tool paths from triangle meshes, drip-fed to a SINUMERIK 802D-class control.
// Exit status: 0 success, 1 runtime failure (line lost, controller alarm), 2 bad usage or bad input.
#include <CLI/CLI.hpp>
#include <csignal>
#include <exception>
#include <iostream>

#include "app/commands/command_table.h"
#include "app/threads_option.h"
#include "common/error.h"
#include "common/log.h"
#include "common/thread_limit.h"

namespace {

int run(int argc, char** argv) {
  CLI::App root{"spiraldnc: spiral finishing tool paths from triangle meshes, streamed to a SINUMERIK 802D"};
  root.name("spiraldnc");
  root.set_version_flag("--version", std::string("spiraldnc ") + SPIRALDNC_VERSION);
  root.require_subcommand(1, 1);
  bool verbose = false;
  bool quiet = false;
  root.add_flag("-v,--verbose", verbose, "Log debug messages to stderr")->configurable(false);
  root.add_flag("-q,--quiet", quiet, "Log errors only");
  const app::CommandTable table = app::add_all_commands(root);

  // The first word that is not an option must name a command; CLI11 alone would only say one is required.
  for (int i = 1; i < argc; ++i) {
    const std::string word = argv[i];
    if (word.starts_with("-")) continue;
    const auto commands = root.get_subcommands([&](const CLI::App* c) { return c->get_name() == word; });
    if (commands.empty()) {
      std::cerr << "spiraldnc: unknown command '" << word << "' (see spiraldnc --help)\n";
      return common::kExitInput;
    }
    break;
  }

  try {
    root.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return root.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return root.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return root.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "spiraldnc: " << e.what() << " (see spiraldnc --help)\n";
    return common::kExitInput;
  }
  common::init_logging(quiet     ? common::Verbosity::Quiet
                       : verbose ? common::Verbosity::Verbose
                                 : common::Verbosity::Normal);
  const common::ThreadLimit thread_limit(app::requested_threads());
  for (const auto& entry : table) {
    if (entry.command->parsed()) return entry.action();
  }
  std::cerr << "spiraldnc: no command given (see spiraldnc --help)\n";
  return common::kExitInput;
}

}  // namespace

int main(int argc, char** argv) {
  // A file size limit (ulimit -f) then fails the write that passes it (EFBIG), which the journal answers by
  // stopping at a block boundary, instead of killing the process mid-block.
  std::signal(SIGXFSZ, SIG_IGN);
  try {
    return run(argc, argv);
  } catch (const common::InputError& e) {
    std::cerr << "spiraldnc: " << e.what() << "\n";
    return common::kExitInput;
  } catch (const common::RuntimeError& e) {
    std::cerr << "spiraldnc: " << e.what() << "\n";
    return common::kExitRuntime;
  } catch (const std::bad_alloc&) {
    std::cerr << "spiraldnc: out of memory\n";
    return common::kExitRuntime;
  } catch (const std::exception& e) {
    std::cerr << "spiraldnc: internal error: " << e.what() << "\n";
    return common::kExitRuntime;
  }
}
