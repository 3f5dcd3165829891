#pragma once
// BlockInterpreter: one received line -> what the control does with it, through engine's G-code module
// (parse_block, then ModalState::apply, which validates before it commits). The simulator never parses
// G-code itself, so it accepts and refuses exactly what the post-processor and the streamer's check do.
// Subprograms sent before the main program are stored, and a call's blocks run one by one (ProgramFlow).
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "common/machine_profile.h"
#include "engine/gcode/dialect.h"
#include "engine/gcode/modal_state.h"
#include "engine/gcode/program_flow.h"
#include "engine/toolpath/motion_segment.h"
#include "engine/toolpath/move.h"

namespace simulator {

struct BlockOutcome {
  std::optional<std::string> error;  // the parser's / modal state's reason ("3:5: unknown word ..."); else ok
  std::optional<engine::Move> move;  // when the block moves the tool (absolute tip, mm)
  std::optional<engine::MotionSegment> motion;  // the move as the interpolator times it (group 10 applied)
  double dwell_s = 0;                           // G4
  bool program_end = false;                     // M2 / M30
  bool stop = false;                            // M0 / M1: the path stops here
  bool exact_stop = false;                      // the move ends at standstill (G60 in force, or G9)
  std::optional<long> n_number;                 // the block's N word
  bool calls_follow = false;                    // a call: its blocks come from interpret_called() before the next line
  std::string key;                              // the line's text, or "\x01<n>" for the n-th called block (look-ahead)
};

class BlockInterpreter {
 public:
  explicit BlockInterpreter(const common::MachineProfile& machine);

  /// Parses and applies one line (without LF) numbered `line_number` (1-based). On error nothing changes.
  /// Lines inside a subprogram's definition (%_N_NAME_SPF .. M17) are stored, not run: an empty outcome.
  BlockOutcome interpret(std::string_view line, std::size_t line_number);
  /// True while a call has blocks left to run; interpret_called() runs the next one.
  bool calls_open() const { return flow_.calls_open(); }
  BlockOutcome interpret_called();
  /// A copy that reads ahead (the look-ahead's preview of buffered blocks): it logs nothing.
  BlockInterpreter preview_copy() const;
  /// A line longer than the block length limit (the receive buffer saw no LF in time): its error message.
  std::string too_long_reason(std::size_t line_number, std::size_t length_chars) const;

  /// Control reset / new program: modal state back to power-on, the tool tip where it is; the stored
  /// subprograms stay.
  void reset_keep_position();
  /// Where the tool tip stands (power on at a given position).
  void set_position(const engine::Vec3& tip_mm) { state_.position_tip_mm = tip_mm; }
  const engine::ModalState& state() const { return state_; }
  const engine::DialectLimits& limits() const { return limits_; }

 private:
  engine::DialectLimits limits_;
  double rapid_mm_per_min_;
  common::MachineDynamics dynamics_;
  BlockOutcome run(const engine::FlowStep& step);

  engine::ModalState state_;
  engine::ProgramFlow flow_;
  std::size_t called_run_ = 0;      // called blocks run so far (their look-ahead keys)
  bool compensation_told_ = false;  // the G41/G42 warning is logged once a program
};

}  // namespace simulator
