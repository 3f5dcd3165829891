#pragma once
// The simulator's trace (simulator/controller/trace_writer.h) read back as moves, so a dry run is verified
// on what the simulated controller executed:
//   block,x,y,z,feed_mm_min        one row per executed motion block, its end point (tool tip, mm);
//   12,10.0000,5.0000,-1.2000,800.0  feed 0 = rapid (G0), else a straight feed move from the previous row.
// Known limits: the trace has no arc centres, so an executed G2/G3 is verified as its chord; the position
// before the first row is unknown, so the first row is the start (its own block is not cut).
#include <cstddef>
#include <filesystem>

#include "engine/toolpath/move_sink.h"

namespace engine {

/// Whether the file at `path` starts with the trace header line (false for a G-code program).
bool is_trace_csv(const std::filesystem::path& path);

/// Feeds the trace's rows into `sink` (begin() at the first row, end() after the last); returns the rows read.
/// Throws common::InputError "FILE:LINE: reason" for a missing file, a bad header or a malformed row.
std::size_t read_trace_csv(const std::filesystem::path& path, MoveSink& sink);

}  // namespace engine
