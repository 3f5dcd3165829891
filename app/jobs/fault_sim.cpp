#include "app/jobs/fault_sim.h"

#include <csignal>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/jobs/simulator_launch.h"
#include "common/error.h"

namespace app {

namespace fs = std::filesystem;

Sim start_sim(const FaultBench& b, const fs::path& dir, int index, const std::vector<std::string>& faults,
              const std::string& start, bool parity) {
  Sim s;
  s.trace = dir / ("trace-" + std::to_string(index) + ".csv");
  s.report = dir / ("sim-" + std::to_string(index) + ".json");
  SimulatorLaunch launch;
  launch.speed = b.speed;
  launch.baud = b.baud;
  launch.machine_profile = b.machine_profile;
  launch.port_profile = parity ? b.parity_port_profile : b.port_profile;
  launch.trace = s.trace;
  launch.report = s.report;
  launch.faults = faults;
  launch.start = start;
  launch.stderr_path = dir / ("sim-" + std::to_string(index) + ".err");
  RunningSimulator running = start_simulator(launch, 20);
  s.process = std::move(running.process);
  s.device = running.device;
  return s;
}

SimEnd finish_sim(Sim& s, double timeout_s) {
  if (s.process->wait(timeout_s) < 0) {
    s.process->signal(SIGTERM);
    s.process->wait(10);
  }
  std::ifstream in(s.report);
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.contains("position_mm"))
    throw common::RuntimeError(s.report.string() + ": the simulator wrote no report");
  const auto& p = j.at("position_mm");
  std::ostringstream text;
  text.precision(17);
  text << p.at("x").get<double>() << "," << p.at("y").get<double>() << "," << p.at("z").get<double>();
  return {text.str(), j.value("program_end_seen", false)};
}

}  // namespace app
