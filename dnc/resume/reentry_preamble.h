#pragma once
// The re-entry preamble a resumed job sends before the program's restart line (sent verbatim after it):
//   1. the program's header lines (%_N_NAME_MPF, ;$PATH=...), as the original program has them
//   2. the machine's safe start block (MachineProfile::safe_start_block, e.g. "G90 G17 G71 G94")
//   3. the modal state in force at the restart line: G90/G91, plane, units, feed mode, work offset, T D,
//      S and M3/M4/M5, coolant, F (engine::ModalState::modal_words() without its motion word), group 10
//      (G60/G64/G641 ADIS=) and 21 (SOFT/BRISK), then the R parameters not 0 (R1=5 R2=.25 ...)
//   4. G90 G71 G94 G0 Z<safe>                   retract FIRST: nothing moves in X/Y below the safe height
//   5. G0 X<x> Y<y>                             above the re-entry point (the restart line's start point)
//   6. G1 Z<z> F<plunge>                        plunge at the plunge feed
//   7. restore what 4-6 changed: G91, units other than G71, G95, G0 motion, F of the program (when any differ)
// Without a known position (restart before the program's first Z) steps 5 and 6 are left out: the program's
// own moves position the tool from the safe height.
// Known limit: a restart line that continues a modal G2/G3 without its own motion word is refused (an
// arc word alone is not a valid block); choose another with --from-block.
#include <string>
#include <vector>

#include "common/machine_profile.h"
#include "engine/gcode/modal_state.h"

namespace dnc {

struct ReentryInput {
  std::vector<std::string> header_lines;  // from the program (may be empty)
  engine::ModalState state_before;        // in force before the restart line; position = re-entry point
  bool restart_has_motion_word = false;   // the restart line programs G0/G1/G2/G3 itself
  bool position_known = true;             // false (no Z programmed yet): retract only, no XY and plunge
};

/// The preamble lines (no line ends). Throws InputError when re-entry at this line is not possible.
std::vector<std::string> reentry_preamble(const ReentryInput& input, const common::MachineProfile& machine);

}  // namespace dnc
