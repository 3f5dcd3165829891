#include "common/log.h"

#include <spdlog/sinks/stdout_sinks.h>

namespace common {

void init_logging(Verbosity verbosity) {
  spdlog::drop("spiraldnc");  // a second call (tests) replaces the logger
  auto logger = spdlog::stderr_logger_st("spiraldnc");
  logger->set_pattern("[%l] %v");
  logger->set_level(verbosity == Verbosity::Quiet     ? spdlog::level::err
                    : verbosity == Verbosity::Verbose ? spdlog::level::debug
                                                      : spdlog::level::info);
  spdlog::set_default_logger(logger);
}

}  // namespace common
