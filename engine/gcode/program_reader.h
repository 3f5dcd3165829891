#pragma once
// ProgramReader: a whole program (stream or file, read in constant memory) -> blocks -> ModalState -> Moves
// into an engine::MoveSink (the Z-map verifier, the re-post, tests). Errors carry line and column.
//
//   bytes --LineSplitter--> lines --parse_block--> Block --ModalState::apply--> Move --> MoveSink
#include <cstddef>
#include <filesystem>
#include <functional>
#include <istream>
#include <vector>

#include "engine/gcode/block.h"
#include "engine/gcode/dialect.h"
#include "engine/gcode/gcode_error.h"
#include "engine/gcode/modal_state.h"
#include "engine/toolpath/move_sink.h"

namespace engine {

struct ReadOptions {
  DialectLimits limits;
  Vec3 start_tip_mm;                // tool tip before the first block (the sink's begin() gets it)
  bool stop_at_first_error = true;  // false: keep going (the failed block changes nothing), collect all
  std::size_t max_errors = 100;     // collected errors are capped at this many
  bool require_header = false;      // true: the first non-blank line must be %_N_NAME_MPF
};

struct ReadResult {
  std::vector<GcodeError> errors;  // in line order; empty when the program is clean
  std::size_t lines = 0;
  std::size_t blocks = 0;  // lines with words (comments, header, blanks not counted)
  std::size_t moves = 0;
  std::size_t bytes = 0;
  bool program_end_seen = false;  // M2 or M30
  std::string program_name;       // from the header, empty without one
  ModalState final_state;
  bool ok() const { return errors.empty(); }
};

/// Called for every block that validated, with the state after it (the simulator and the scan use it).
using BlockObserver = std::function<void(const Block&, const ModalState& after, std::size_t line_offset)>;

/// Reads `in` to its end (or the first error), feeding every move to `sink` (begin() first, end() last,
/// end() also when stopped by an error). Never throws on bad program text; stream failures are IO errors
/// thrown as common::RuntimeError.
ReadResult read_program(std::istream& in, MoveSink& sink, const ReadOptions& options = {},
                        const BlockObserver& observer = {});

/// As above from a file; throws common::InputError naming the file when it cannot be opened.
ReadResult read_program_file(const std::filesystem::path& path, MoveSink& sink, const ReadOptions& options = {},
                             const BlockObserver& observer = {});

/// Reads a program file and throws GcodeInputError ("FILE:LINE:COLUMN: reason", exit 2) on its first error.
ReadResult read_program_file_or_throw(const std::filesystem::path& path, MoveSink& sink,
                                      const ReadOptions& options = {});

}  // namespace engine
