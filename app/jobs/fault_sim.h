#pragma once
// The fault campaign's simulators: `spiraldnc sim --once` as its own process on a pty, and how it ended.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "app/jobs/fault_run.h"
#include "common/child_process.h"

namespace app {

/// A simulator of a run, on its pty, writing trace-N.csv and sim-N.json into the run's folder.
struct Sim {
  std::unique_ptr<common::ChildProcess> process;
  std::string device;
  std::filesystem::path trace, report;
};

/// Starts simulator `index` of a run in `dir` with `faults` (sim --fault specs), standing at `start` ("x,y,z";
/// "" for 0,0,0), on the parity port profile when `parity`. RuntimeError when it does not come up.
Sim start_sim(const FaultBench& bench, const std::filesystem::path& dir, int index,
              const std::vector<std::string>& faults, const std::string& start, bool parity);

/// How a control ended: where the tool stands ("x,y,z" for the next simulator's --start) and whether it ran
/// the program to its end (M30): what the operator sees on the control's screen.
struct SimEnd {
  std::string stop;
  bool program_ended = false;
};

/// Lets the control finish on its own (--once: program end, alarm, reset, power off, its data timeout)
/// within `timeout_s`, else stops it; reads its report. RuntimeError when it wrote none.
SimEnd finish_sim(Sim& sim, double timeout_s);

}  // namespace app
