#pragma once
// Choosing where a resumed job restarts (pure apart from reading the program):
//
//   program bytes of the last segment:  |== executed for sure ==|== maybe in the control's buffer ==|== not sent ==|
//                                        restart_offset          drained - buffer - margin          drained
//   first unsure line  = the line holding byte (drained - preamble - buffer_size - margin), one line earlier
//                        still (the block in execution has left the buffer but may not have finished)
//   restart line       = that line when the tool can be brought to its start point from above (retract, XY,
//                        plunge), else the nearest earlier line that can (engine::scan_to_block's re-entry
//                        point: not inside a helix, not continuing a modal arc), on any 3-axis program, with
//                        or without ;RESUME marks. Before the program's first Z: its first line with words
//                        (the whole program again, after the header and a retract: from_start).
// `drained` counts bytes that left the sender (modelled wire and TIOCOUTQ), so a dead line never makes the
// restart later than the control can have reached: material is never skipped, at most a buffer's worth
// plus one block is cut again.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "common/machine_profile.h"
#include "dnc/journal/journal_reader.h"
#include "engine/gcode/modal_state.h"

namespace dnc {

struct RestartChoice {
  std::size_t first_unsure_line = 1;  // first line that may not have executed
  std::size_t restart_line = 1;       // where the program is resent from
  std::uintmax_t restart_offset = 0;  // byte offset of that line
  engine::ModalState state_before;    // state in force there (position = re-entry point)
  bool from_start = true;             // the whole program again from its first line with words
  bool restart_has_motion_word = false;
  bool position_known = false;  // a Z was programmed before the restart line (else no XY/plunge)
  std::string why;              // one line for the log ("line 340 cannot be entered from above (...)")
};

/// How the operator named the restart block, if they did.
struct OperatorTarget {
  enum class By { None, BlockNumber, Line } by = By::None;
  long value = 0;
};

/// The first line that may not have executed, from the journal's last progress (see above).
/// `margin_bytes` covers bytes in flight the drained count cannot see.
std::size_t first_unsure_line(const JournalState& journal, const std::filesystem::path& program,
                              std::size_t buffer_size_bytes, std::size_t margin_bytes);

/// The restart choice; throws InputError when an operator target does not exist in the program.
RestartChoice choose_restart(const JournalState& journal, const std::filesystem::path& program,
                             const common::MachineProfile& machine, OperatorTarget target,
                             std::size_t margin_bytes = 32);

}  // namespace dnc
