#pragma once
// scan_to_block: for resume. Reads a program up to block N and returns the modal state in force just before
// it and the last re-entry point at or before it: a block the tool can be brought to from above (retract, XY
// over its start point, plunge) on any 3-axis program, spiraldnc's own or a foreign one, ";RESUME" marks or
// not. Not a re-entry point:
//   - a block before the program's first Z (the start point's height is unknown) or after M2/M30;
//   - a block that continues a modal G2/G3 without its own G word (an arc's words alone are no block);
//   - a block that starts where a helix (a G2/G3 that changes Z) left the tool: the tool is inside the bore
//     it is cutting, and coming down on that point from above is not how the bore was entered. The scan
//     steps back to the helix's first block, whose start point is the bore's entry.
// Known limit: an undercut (material above the start point that the path went under sideways) cannot be
// seen in a program alone; an operator who knows of one names the restart block (--from-block).
// Calls (L12 P3 / NAME) are run through the subprograms stored before the main program, so the state after a
// call is where the subprogram left it; lines inside a subprogram's definition are never targets.
// The streamer resends the subprograms and the header, the re-entry point's modal_words(), a retract to safe Z, an
// XY positioning above state_before.position_tip_mm, and then the program from the re-entry point's line.
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <istream>
#include <optional>
#include <string>

#include "engine/gcode/dialect.h"
#include "engine/gcode/modal_state.h"

namespace engine {

/// How the target block is named: by its N word, or by its 1-based line number (programs without N).
struct BlockTarget {
  enum class By { BlockNumber, Line } by = By::BlockNumber;
  long value = 0;
  static BlockTarget block_number(long n) { return {By::BlockNumber, n}; }
  static BlockTarget line(long line_number) { return {By::Line, line_number}; }
};

struct ReentryPoint {
  long block_number = -1;       // N word of the block (-1: the block has none)
  std::size_t line = 0;         // 1-based line of the block
  std::size_t byte_offset = 0;  // offset of that line's first byte: resend from here
  ModalState state_before;      // state in force before the block (position = its start point)
};

struct ScanResult {
  bool found = false;                         // the target block exists (when false the other fields describe the end)
  std::size_t line = 0;                       // line of the target block
  std::size_t byte_offset = 0;                // offset of the target block's first byte
  ModalState state_before;                    // state in force just before the target block
  std::optional<ReentryPoint> reentry_point;  // last re-entry point at or before the target (see above)
  // Why the last block after the re-entry point, up to the target, is not one (empty: the target is one).
  std::string not_reentry_why;
  std::size_t blocks_scanned = 0;
  double highest_tip_z_mm = -INFINITY;  // highest absolute tip Z a scanned block moved to (-inf: none)
  // Offset of the main program's header line when one was scanned. Subprograms stored before it (the bytes
  // before this offset) are sent again before a resumed main program, so its calls find them.
  std::optional<std::size_t> main_header_offset;
};

struct ScanOptions {
  DialectLimits limits;
  Vec3 start_tip_mm;  // tip before the first block
};

/// Scans `program` up to the target in constant memory. Throws GcodeInputError (exit 2) when a block before
/// the target is invalid: a resume must not start from a state the control would not have reached.
ScanResult scan_to_block(std::istream& program, BlockTarget target, const ScanOptions& options = {});

/// As above from a file; throws common::InputError naming the file when it cannot be opened.
ScanResult scan_file_to_block(const std::filesystem::path& program, BlockTarget target,
                              const ScanOptions& options = {});

}  // namespace engine
