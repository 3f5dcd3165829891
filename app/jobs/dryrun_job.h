#pragma once
// The dry run: what a machinist does before cutting metal, in one command.
//
//   STEP 1 plan     mesh --plan job--> DIR/program.mpf                        (app/jobs/plan_job.h)
//   STEP 2 stream   spiraldnc sim (child process on a pty) <--streamer-- program, journal DIR/job.journal
//   STEP 3 resume   interrupted by a --fault? a fresh simulator at the position the tool stopped, and
//                   `resume` from the journal, as a user would (at most a few times)
//   STEP 4 verify   the simulators' traces joined (what was EXECUTED, not what was planned) -> Z-map
//                   against the mesh -> DIR/verify.json, DIR/errormap.png
//   STEP 5 summary  one screen for the machinist, DIR/dryrun.json for tools
#include <optional>
#include <string>
#include <vector>

#include "app/jobs/plan_job.h"

namespace app {

struct DryrunArgs {
  PlanJobArgs plan;  // plan.mesh empty: the bundled sample, data/sample-part.stl
  std::string out_dir = "out/dryrun";
  std::optional<int> baud;             // default: 57600 (the sample finishes in well under a minute)
  double speed = 20;                   // simulated execution runs this many times faster than real time
  std::vector<std::string> faults;     // simulator fault specs for the first send (drop-at-byte=N, ...)
  std::optional<double> allowance_mm;  // default: the scallop height
  double grid_mm = 0;                  // Z-map cell; 0: part size / 500
  int max_resumes = 3;
};

/// Declares the dry-run options on `command`.
void add_dryrun_options(CLI::App& command, DryrunArgs& args);

/// Runs STEP 1-5; returns 1 when the part would be scrapped or the job stopped (gouge, rapid through material,
/// overflow), 0 otherwise (under-cut and coverage shortfalls are warnings in the summary).
int run_dryrun(const DryrunArgs& args);

}  // namespace app
