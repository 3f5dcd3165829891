#include "app/jobs/fault_sim.h"

#include <csignal>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "common/error.h"

namespace app {

namespace fs = std::filesystem;
using common::ChildProcess;

Sim start_sim(const FaultBench& b, const fs::path& dir, int index, const std::vector<std::string>& faults,
              const std::string& start, bool parity) {
  Sim s;
  s.trace = dir / ("trace-" + std::to_string(index) + ".csv");
  s.report = dir / ("sim-" + std::to_string(index) + ".json");
  std::vector<std::string> args = {"sim",
                                   "--once",
                                   "--speed",
                                   std::to_string(b.speed),
                                   "--baud",
                                   std::to_string(b.baud),
                                   "--profile",
                                   b.machine_profile.string(),
                                   "--port-profile",
                                   (parity ? b.parity_port_profile : b.port_profile).string(),
                                   "--trace",
                                   s.trace.string(),
                                   "--report",
                                   s.report.string()};
  for (const auto& f : faults) args.insert(args.end(), {"--fault", f});
  if (!start.empty()) args.insert(args.end(), {"--start", start});
  s.process = std::make_unique<ChildProcess>(ChildProcess::self_binary(), args,
                                             (dir / ("sim-" + std::to_string(index) + ".err")).string());
  const std::string first = s.process->read_line(20);
  if (first.rfind("port: ", 0) != 0) throw common::RuntimeError("bench faults: the simulator printed '" + first + "'");
  s.device = first.substr(6);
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
