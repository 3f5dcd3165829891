#include "app/jobs/simulator_launch.h"

#include "common/error.h"

namespace app {

std::vector<std::string> simulator_arguments(const SimulatorLaunch& launch) {
  std::vector<std::string> args = {"sim",
                                   "--mode",
                                   "execute",
                                   "--once",
                                   "--speed",
                                   std::to_string(launch.speed),
                                   "--baud",
                                   std::to_string(launch.baud),
                                   "--profile",
                                   launch.machine_profile.string(),
                                   "--port-profile",
                                   launch.port_profile.string(),
                                   "--trace",
                                   launch.trace.string(),
                                   "--report",
                                   launch.report.string()};
  for (const auto& f : launch.faults) args.insert(args.end(), {"--fault", f});
  if (!launch.start.empty()) args.insert(args.end(), {"--start", launch.start});
  return args;
}

RunningSimulator start_simulator(const SimulatorLaunch& launch, double timeout_s) {
  RunningSimulator sim;
  sim.process = std::make_unique<common::ChildProcess>(common::ChildProcess::self_binary(), simulator_arguments(launch),
                                                       launch.stderr_path.string());
  const std::string first = sim.process->read_line(timeout_s);
  if (!first.starts_with("port: ")) throw common::RuntimeError("simulator: unexpected first line '" + first + "'");
  sim.device = first.substr(6);
  return sim;
}

}  // namespace app
