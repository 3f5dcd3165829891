#pragma once
// The fault campaign's set-up: its profile files and its programs, each streamed once without a fault.
//   machine: the bundled 802D profile with a 4 KB reload buffer (a short program is then several buffers
//            long, so restarts land inside it) and a 1 s data timeout (what a stopped streamer outlasts)
//   port:    the bundled 115200 8N1 profile at the campaign's rate, and a copy with even parity (noise)
//   programs: the bundled sample's program as planned, cut to its first 420 lines and ended with a retract
//            (;RESUME marks, N numbers); and a foreign finishing program as another CAM system writes one
//            (one approach, one continuous feed path, R parameters, arcs, no marks, no N numbers)
#include <filesystem>
#include <vector>

#include "app/jobs/fault_run.h"

namespace app {

/// Writes the profile files into `dir`.
FaultBench fault_bench_setup(const std::filesystem::path& dir, int baud, double speed);

/// InputError unless `which` is "all", "sample" or "foreign".
void require_program_choice(const std::string& which);

/// Writes the programs (`which`: "all", "sample" or "foreign"; InputError otherwise) into `dir` and streams
/// each once without a fault (its reference run).
std::vector<FaultProgram> fault_programs(const FaultBench& bench, const std::filesystem::path& dir,
                                         const std::string& which);

/// Streams `path` once without a fault (in `dir`) and keeps its trace as the reference.
FaultProgram prepare_fault_program(const FaultBench& bench, const std::filesystem::path& path,
                                   const std::filesystem::path& dir);

/// The foreign program: `moves` feed blocks on a wavy zigzag.
std::string foreign_finishing_program(int moves);

}  // namespace app
