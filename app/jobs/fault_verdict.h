#pragma once
// Judging one interrupted job from what the controller executed (the simulators' traces), not from what
// the streamer believes it sent. Pure: the traces are read by the caller.
//
//   reference run (no fault)  : line 8 9 10 11 12 13 14 15 16 17 ...                  M30
//   send 1 (fault at line 13) : line 8 9 10 11 12 13|
//   send 2 (resumed at 11)    : retract, XY, plunge | 11 12 13 14 15 16 17 ...          M30
//                                                     ^^^^^^^^ overlap: cut again, allowed when it lies
//                                                     within a reload buffer (and its margin) of the stop
// A resumed trace numbers its blocks from the preamble's first line: program line = block - preamble lines
// - 1 + restart line. Rows at or below the preamble's line count are the re-entry moves.
#include <cstddef>
#include <string>
#include <vector>

#include "engine/core/vec3.h"

namespace app {

/// One executed motion block of a trace (`block,x,y,z,feed_mm_min`).
struct TraceRow {
  std::size_t block = 0;
  engine::Vec3 tip_mm;
  double feed_mm_per_min = 0;  // 0: rapid
};

/// Reads a simulator trace; a missing or empty file is an empty trace (the control executed nothing).
std::vector<TraceRow> read_trace_rows(const std::string& path);

/// One send of the job as the control executed it.
struct ExecutedSend {
  std::vector<TraceRow> rows;
  std::size_t restart_line = 1;    // program line this send started at (1: the first send)
  std::size_t preamble_lines = 0;  // lines sent before that line (the resume's re-entry preamble; 0: first send)
  engine::Vec3 start_tip_mm;       // where the tool stood when the send began
};

struct FaultJudgeInput {
  std::vector<TraceRow> reference;         // the same program, streamed without a fault
  std::vector<ExecutedSend> sends;         // in order
  std::vector<std::size_t> line_end_byte;  // [line]: program bytes up to the end of that line ([0] = 0)
  std::size_t overlap_bytes = 0;           // reload buffer + margin: what a restart may cut again
  double safe_z_mm = 0;                    // the re-entry's retract height
  // Before this line the program has not yet named X, Y and Z: a move's end there depends on where the tool
  // stood at power on, so it is not compared (only that the line ran).
  std::size_t all_axes_from_line = 1;
};

struct FaultVerdict {
  std::size_t blocks_lost = 0;                      // reference lines never executed with their end point
  std::size_t blocks_repeated_outside_overlap = 0;  // executed again, but before the allowed overlap
  std::size_t blocks_corrupted = 0;                 // executed to another end point than the program's
  std::size_t unsafe_reentries = 0;                 // a restart whose first moves are not retract, XY, plunge
  std::size_t overlap_bytes_max = 0;                // program bytes from a restart line to the last line run before
  std::string why;                                  // the first finding, for the run's report ("" when clean)
  bool clean() const {
    return blocks_lost + blocks_repeated_outside_overlap + blocks_corrupted + unsafe_reentries == 0;
  }
};

/// Judges the sends against the reference (see the picture above).
FaultVerdict judge_fault_run(const FaultJudgeInput& input);

}  // namespace app
