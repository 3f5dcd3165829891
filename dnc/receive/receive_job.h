#pragma once
// receive_job: a program the control sends (its "send" softkey, program output over V24) stored as a file.
//
//   SerialLine --bytes--> PunchFramer --text--> engine's program reader (check) --> FILE (write, fsync, rename)
//        ^                    | ends at the EOT character, or when the line stays idle for `idle_timeout_s`
//        +-- XON when ready; XOFF when the driver's input queue backs up, XON once it has drained
//
// The file is written whatever the check finds (it is what the control holds), and the errors are reported
// with line and column, as `post --check` reports them.
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "common/port_profile.h"
#include "engine/gcode/dialect.h"
#include "engine/gcode/gcode_error.h"

namespace dnc {

struct ReceiveRequest {
  std::string device;
  common::PortProfile port;
  std::filesystem::path output;
  engine::DialectLimits limits;  // the control's: block length, name length
  double idle_timeout_s = 5;     // once the program has begun, this long without a byte ends it
  double wait_s = 0;             // before the first byte: give up after this long (0: wait until stopped)
};

struct ReceiveResult {
  std::size_t wire_bytes = 0;     // every byte taken off the line
  std::size_t program_bytes = 0;  // the stored text
  std::size_t lines = 0;
  std::string program_name;   // from the first header
  std::size_t programs = 0;   // programs in the transfer (one per '%' header)
  double seconds = 0;         // first byte to last byte
  double line_fraction = 0;   // wire bytes / (line rate x seconds)
  bool ended_by_eot = false;  // else by the idle timeout
  std::size_t xoff_sent = 0;
  std::vector<engine::GcodeError> errors;  // what the reader refused, in line order
};

/// Receives one transfer and writes it to `request.output` atomically. Throws common::InputError for a
/// device that is not a tty or bad settings, common::RuntimeError when the port fails, nothing arrives
/// within `wait_s`, or the line goes quiet before any '%' header.
ReceiveResult receive_program(const ReceiveRequest& request);

}  // namespace dnc
