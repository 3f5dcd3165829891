#pragma once
// Logging to stderr with a level ("[warn] ..."); results go to stdout or files, never through here.
#include <spdlog/spdlog.h>

namespace common {

enum class Verbosity { Quiet, Normal, Verbose };

/// Sets up the stderr logger once per process: Quiet shows errors only, Verbose shows debug.
void init_logging(Verbosity verbosity);

}  // namespace common
