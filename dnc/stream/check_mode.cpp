#include "common/error.h"
#include "dnc/stream/block_checker.h"

namespace dnc {

CheckMode parse_check_mode(const std::string& text) {
  if (text == "strict") return CheckMode::Strict;
  if (text == "warn") return CheckMode::Warn;
  if (text == "off") return CheckMode::Off;
  throw common::InputError("--check " + text + ": expected strict, warn or off");
}

}  // namespace dnc
