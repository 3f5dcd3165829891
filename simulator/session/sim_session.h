#pragma once
// SimSession: one simulated control on its own pty (or, with --listen, a TCP port as a serial device server
// offers one), driven by ONE Boost.Asio io_context:
//   steady_timer    the tick (1 ms while data flows or blocks run, 5 ms when idle): wire pacing, execution
//   stream_descriptor on the pty master: wakes an idle tick as soon as the sender writes
//   signal_set      SIGINT/SIGTERM end the session cleanly (report written)
//   ControlServer   --control SOCKET (HMI state as JSON lines)
// The wire: bytes are taken off the master no faster than baud / bits-per-char (WirePacer), and never past
// the byte at which the controller's next XOFF is due. When the sender's kernel obeys our XOFF (IXON on the
// slave; TIOCPKT reports its output stopped) the bytes still in the pty are the sender's transmit queue:
// they are held (not read) until our XON, as a UART would hold them.
#include <filesystem>
#include <optional>
#include <ostream>
#include <string>

#include "common/machine_profile.h"
#include "common/port_profile.h"
#include "simulator/controller/controller.h"
#include "simulator/faults/fault_spec.h"

namespace simulator {

struct SessionOptions {
  common::MachineProfile machine;
  common::PortProfile port;
  int baud = 19200;  // the wire's rate (the profile's unless --baud)
  double speed = 1;  // simulated seconds per real second
  SimMode mode = SimMode::Execute;
  FaultPlan faults;
  std::optional<std::filesystem::path> link;        // symlink to the slave
  std::optional<std::string> listen;                // HOST:PORT: a TCP port instead of the pty
  std::optional<std::filesystem::path> trace;       // CSV of executed motion blocks
  std::optional<std::filesystem::path> receive_to;  // receive mode: the stored program
  std::optional<std::filesystem::path> report;      // JSON at exit
  std::optional<std::filesystem::path> control;     // Unix socket of the HMI
  std::optional<std::filesystem::path> alarms;      // alarm table (default config/alarms.toml)
  bool once = false;                                // exit after program end, alarm, reset or power off
  engine::Vec3 start_tip_mm;                        // tool tip at power on (--start X,Y,Z)
  double override_pct = 100;                        // feed override at power on (--override PCT, 0-120)
};

struct SessionResult {
  HmiState final_state;
  int exit_code = 0;  // 0 clean; 1 alarm or power off (common::kExitRuntime)
};

/// Opens the pty (or the TCP port), prints "port: /dev/pts/N" ("port: tcp://HOST:PORT") (flushed) as the
/// first line of `out`, serves the line until a
/// signal or (with --once) the end, writes the report, trace and received program. Throws InputError for bad
/// options/paths, RuntimeError when the pty cannot be opened.
SessionResult run_sim_session(const SessionOptions& options, std::ostream& out);

}  // namespace simulator
