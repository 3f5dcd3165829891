#pragma once
// The simulated control as its own process: `spiraldnc sim --mode execute --once` on a new pty, as the dry run
// and the fault campaign start it, and the device of its pty (the first line it prints).
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "common/child_process.h"

namespace app {

/// What one simulator is started with.
struct SimulatorLaunch {
  double speed = 1;  // times real time
  int baud = 0;      // the line rate
  std::filesystem::path machine_profile, port_profile;
  std::filesystem::path trace, report;  // the CSV trace and the JSON report it writes
  std::vector<std::string> faults;      // sim --fault specs
  std::string start;                    // "x,y,z" where the tool stands; "" for 0,0,0
  std::filesystem::path stderr_path;    // its standard error, or "" to share ours
};

/// The `sim` arguments of `launch`.
std::vector<std::string> simulator_arguments(const SimulatorLaunch& launch);

/// A simulator that came up: its process and its pty's device.
struct RunningSimulator {
  std::unique_ptr<common::ChildProcess> process;
  std::string device;
};

/// Starts the simulator and waits up to `timeout_s` for its "port: DEVICE" line. RuntimeError when it prints
/// something else or nothing.
RunningSimulator start_simulator(const SimulatorLaunch& launch, double timeout_s);

}  // namespace app
