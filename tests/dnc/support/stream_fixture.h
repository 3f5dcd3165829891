#pragma once
// Helpers for streaming tests (header-only): a request for a program over a PtyController at some baud.
#include <sstream>

#include "common/machine_profile.h"
#include "common/port_profile.h"
#include "dnc/stream/stream_request.h"

namespace dnc_test {

inline common::PortProfile test_port(int baud) {
  common::PortProfile p = common::default_port_profile();
  p.baud = baud;
  p.xoff_warn_s = 30;
  return p;
}

inline dnc::StreamRequest test_request(const std::filesystem::path& program, const std::string& device, int baud) {
  dnc::StreamRequest r;
  r.program = program;
  r.device = device;
  r.port = test_port(baud);
  r.machine = common::default_machine_profile();
  r.progress = dnc::ProgressStyle::None;
  return r;
}

}  // namespace dnc_test
